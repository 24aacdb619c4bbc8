//! Tabular Q-learning (S&B section 6.5) with an ε-greedy behaviour policy,
//! as an rlhost agent plugin written in Rust.
//!
//!   Q(S, A) ← Q(S, A) + α [R + γ max_a Q(S', a) − Q(S, A)]
//!
//! Every random draw comes from the seed `create` hands over. It offers the
//! integer fast path, checkpoints and training metrics.

use rlplugin::{
    Agent, Checkpoint, DiscreteAgent, DiscreteTransition, EpisodeEnd, Error, Host, Metric, Params, Reader, Result,
    Rng, Space, TrainingMetrics, Transition, Writer,
};

const ID: &str = "q_learning_rs";
const CHECKPOINT_VERSION: u32 = 1;

#[derive(Clone, Copy, PartialEq)]
enum Schedule {
    Constant,
    Linear,
    Exponential,
}

pub struct QLearning {
    states: u64,
    actions: u64,
    q: Vec<f64>,
    gamma: f64,
    alpha: f64,
    epsilon0: f64,
    schedule: Schedule,
    decay: f64,
    epsilon_min: f64,
    rng: Rng,
    // learning progress
    epsilon: f64,
    episodes: u64,
    // the current episode
    training: bool,
    last_state: u64, // S of the last act
    error_sum: f64,
    error_count: u64,
    last_mean_abs_error: f64,
}

impl QLearning {
    fn epsilon_at(&self, k: u64) -> f64 {
        let e = match self.schedule {
            Schedule::Constant => return self.epsilon0,
            Schedule::Linear => self.epsilon0 - self.decay * k as f64,
            Schedule::Exponential => self.epsilon0 * self.decay.powf(k as f64),
        };
        e.max(self.epsilon_min)
    }

    fn row(&self, s: u64) -> &[f64] {
        let n = self.actions as usize;
        &self.q[s as usize * n..(s as usize + 1) * n]
    }

    /// The first action of highest value.
    fn greedy(&self, s: u64) -> u64 {
        let row = self.row(s);
        let mut best = 0;
        for (a, v) in row.iter().enumerate() {
            if *v > row[best] {
                best = a;
            }
        }
        best as u64
    }

    fn choose(&mut self, s: u64, explore: bool) -> u64 {
        if explore && self.rng.uniform() < self.epsilon {
            self.rng.below(self.actions)
        } else {
            self.greedy(s)
        }
    }

    fn update(&mut self, action: u64, reward: f64, next: u64, terminated: bool) -> Result<()> {
        // S from the last act; A as reported (the action taken, which
        // off-policy Q-learning may learn from even if act chose another).
        let s = self.last_state;
        let a = action;
        // max_a Q(terminal, a) = 0; a truncated episode still bootstraps.
        let max_next = if terminated { 0.0 } else { self.row(next).iter().cloned().fold(f64::NEG_INFINITY, f64::max) };
        let i = (s * self.actions + a) as usize;
        let td_error = reward + self.gamma * max_next - self.q[i];
        self.q[i] += self.alpha * td_error;
        self.error_sum += td_error.abs();
        self.error_count += 1;
        Ok(())
    }
}

impl Agent for QLearning {
    fn create(params: &Params, observation: &Space, action: &Space, _host: Host, seed: u64) -> Result<Self> {
        let (states, actions) = match (observation.n(), action.n()) {
            (Some(s), Some(a)) => (s, a),
            _ => {
                return Err(Error::invalid_argument(format!(
                    "{}: needs discrete observations and actions, got {} -> {}",
                    ID, observation, action
                )))
            }
        };
        let cells = states.checked_mul(actions).filter(|c| *c <= (1 << 28));
        let cells = cells.ok_or_else(|| Error::invalid_argument(format!("{}: {} x {} is too large a table", ID, states, actions)))?;
        let schedule = match params.string("epsilon_schedule")?.as_str() {
            "constant" => Schedule::Constant,
            "linear" => Schedule::Linear,
            "exponential" => Schedule::Exponential,
            other => return Err(Error::invalid_argument(format!("{}: unknown epsilon_schedule '{}'", ID, other))),
        };
        let decay = match params.opt_real("epsilon_decay")? {
            Some(d) => d,
            None if schedule == Schedule::Constant => 0.0,
            None => {
                return Err(Error::invalid_argument(format!(
                    "{}: a decaying epsilon_schedule needs epsilon_decay",
                    ID
                )))
            }
        };
        let epsilon0 = params.real("epsilon")?;
        Ok(QLearning {
            states,
            actions,
            q: vec![params.real("initial_q")?; cells as usize],
            gamma: params.real("gamma")?,
            alpha: params.real("alpha")?,
            epsilon0,
            schedule,
            decay,
            epsilon_min: params.real("epsilon_min")?,
            rng: Rng::new(seed),
            epsilon: epsilon0,
            episodes: 0,
            training: false,
            last_state: 0,
            error_sum: 0.0,
            error_count: 0,
            last_mean_abs_error: 0.0,
        })
    }

    fn begin_episode(&mut self, training: bool) -> Result<()> {
        self.training = training;
        if training {
            self.epsilon = self.epsilon_at(self.episodes);
            self.episodes += 1;
        }
        self.error_sum = 0.0;
        self.error_count = 0;
        Ok(())
    }

    fn act(&mut self, observation: &[f64], explore: bool, action: &mut [f64]) -> Result<()> {
        let s = Space::Discrete(self.states)
            .index_of(observation)
            .ok_or_else(|| Error::invalid_argument(format!("{}: observation {:?} is not a state", ID, observation)))?;
        action[0] = self.act_discrete(s, explore)? as f64;
        Ok(())
    }

    fn observe(&mut self, t: &Transition) -> Result<()> {
        let a = Space::Discrete(self.actions).index_of(t.action);
        let s = Space::Discrete(self.states).index_of(t.next_observation);
        match (a, s) {
            (Some(a), Some(s)) => self.update(a, t.reward, s, t.terminated),
            _ => Err(Error::invalid_argument(format!("{}: the transition is not between states", ID))),
        }
    }

    fn end_episode(&mut self, _reason: EpisodeEnd) -> Result<()> {
        if self.training {
            self.last_mean_abs_error =
                if self.error_count > 0 { self.error_sum / self.error_count as f64 } else { 0.0 };
        }
        self.training = false;
        Ok(())
    }

    fn as_checkpoint(&mut self) -> Option<&mut dyn Checkpoint> {
        Some(self)
    }
    fn as_metrics(&mut self) -> Option<&mut dyn TrainingMetrics> {
        Some(self)
    }
    fn as_discrete(&mut self) -> Option<&mut dyn DiscreteAgent> {
        Some(self)
    }
}

impl DiscreteAgent for QLearning {
    fn act_discrete(&mut self, state: u64, explore: bool) -> Result<u64> {
        let a = self.choose(state, explore);
        self.last_state = state;
        Ok(a)
    }
    fn observe_discrete(&mut self, t: &DiscreteTransition) -> Result<()> {
        self.update(t.action, t.reward, t.next_state, t.terminated)
    }
}

impl TrainingMetrics for QLearning {
    fn training_metrics(&self, out: &mut Vec<Metric>) {
        out.push(Metric { name: "epsilon", value: self.epsilon });
        out.push(Metric { name: "mean_abs_td_error", value: self.last_mean_abs_error });
        out.push(Metric { name: "episodes", value: self.episodes as f64 });
    }
}

impl Checkpoint for QLearning {
    fn save(&self, out: &mut Writer) -> Result<()> {
        out.str(ID)?;
        out.u32(CHECKPOINT_VERSION)?;
        out.u64(self.states)?;
        out.u64(self.actions)?;
        out.f64s(&self.q)?;
        for w in self.rng.state().iter() {
            out.u64(*w)?;
        }
        out.f64(self.epsilon)?;
        out.u64(self.episodes)?;
        out.f64(self.last_mean_abs_error)
    }

    fn load(&mut self, input: &mut Reader) -> Result<()> {
        let id = input.str(256)?;
        if id != ID {
            return Err(Error::invalid_argument(format!("{}: this checkpoint was saved by '{}'", ID, id)));
        }
        if input.u32()? != CHECKPOINT_VERSION {
            return Err(Error::invalid_argument(format!("{}: unknown checkpoint version", ID)));
        }
        let (states, actions) = (input.u64()?, input.u64()?);
        if (states, actions) != (self.states, self.actions) {
            return Err(Error::invalid_argument(format!(
                "{}: the checkpoint holds {} states x {} actions; this agent has {} x {}",
                ID, states, actions, self.states, self.actions
            )));
        }
        let mut q = vec![0.0; self.q.len()];
        input.f64s_into(&mut q)?;
        let mut s = [0u64; 4];
        for w in s.iter_mut() {
            *w = input.u64()?;
        }
        let rng = Rng::from_state(s).ok_or_else(|| Error::io(format!("{}: corrupt generator state", ID)))?;
        let epsilon = input.f64()?;
        let episodes = input.u64()?;
        let last_mean_abs_error = input.f64()?;
        // Nothing changes unless the whole checkpoint was read.
        self.q = q;
        self.rng = rng;
        self.epsilon = epsilon;
        self.episodes = episodes;
        self.last_mean_abs_error = last_mean_abs_error;
        Ok(())
    }
}

rlplugin::export! {
    agent QLearning {
        id: "q_learning_rs",
        name: "Q-learning (Rust)",
        version: "1.0.0",
        description: "Off-policy TD control with an epsilon-greedy policy, written in Rust (S&B 6.5).",
        params: [
            real "gamma" { default 0.99, min 0.0, max 1.0, doc "Discount factor γ." },
            real "alpha" { default 0.1, min 0.0, max 1.0, doc "Constant step size α." },
            real "epsilon" { default 0.1, min 0.0, max 1.0,
                             doc "Exploration ε of the ε-greedy policy (its value in the first training episode)." },
            string "epsilon_schedule" { default "constant", choices ["constant", "linear", "exponential"],
                                        doc "\"constant\", \"linear\" (ε − decay·k) or \"exponential\" (ε·decay^k), k = episodes so far, never below epsilon_min." },
            real "epsilon_decay" { min 0.0, max 1.0,
                                   doc "Required by a decaying schedule: the amount (linear) or factor (exponential) per episode." },
            real "epsilon_min" { default 0.01, min 0.0, max 1.0, doc "Floor of a decaying ε." },
            real "initial_q" { default 0.0, doc "Initial value of every q(s, a)." },
        ],
    },
}
