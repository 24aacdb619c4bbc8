// Statistics across seeds (rl/host/statistics.hpp) and the sweep grid
// (rl/host/sweep.hpp), against values worked out by hand.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <rl/host/errors.hpp>
#include <rl/host/statistics.hpp>
#include <rl/host/sweep.hpp>

using namespace rl::host;

TEST_CASE("statistics: mean and sample standard deviation") {
  const MeanStd m = mean_std({2, 4, 4, 4, 5, 5, 7, 9});
  CHECK(m.mean == Approx(5.0));
  CHECK(m.std == Approx(std::sqrt(32.0 / 7.0)));  // Σ(x − 5)² = 32, n − 1 = 7
  CHECK(mean_std({3.5}).std == 0.0);
}

TEST_CASE("statistics: interquartile mean drops floor(n/4) from each end, as trim_mean(x, 0.25)") {
  CHECK(interquartile_mean({1, 2, 3, 4, 5, 6, 7, 8}) == Approx(4.5));  // mean of 3, 4, 5, 6
  CHECK(interquartile_mean({100, 1, 4, 3, 2}) == Approx(3.0));         // mean of 2, 3, 4
  CHECK(interquartile_mean({1, 2, 30}) == Approx(11.0));               // n = 3: nothing dropped
  CHECK(interquartile_mean({7}) == 7.0);
  CHECK(std::isnan(interquartile_mean({})));
  CHECK(std::isnan(interquartile_mean({1.0, std::nan("")})));
}

TEST_CASE("statistics: bootstrap interval of the mean") {
  SECTION("no spread, one value, no value") {
    const Interval c = bootstrap_ci({3, 3, 3});
    CHECK(c.low == 3.0);
    CHECK(c.high == 3.0);
    CHECK(bootstrap_ci({-2.5}).low == -2.5);
    CHECK(bootstrap_ci({-2.5}).high == -2.5);
    CHECK(std::isnan(bootstrap_ci({}).low));
  }
  SECTION("two values: resample means 0, 1/2, 1 with probabilities 1/4, 1/2, 1/4") {
    // The 2.5% and 97.5% quantiles fall inside the quarter at each end.
    const Interval c = bootstrap_ci({0, 1});
    CHECK(c.low == 0.0);
    CHECK(c.high == 1.0);
    // The 40% interval (30% to 70%) falls inside the middle half.
    const Interval narrow = bootstrap_ci({0, 1}, 0.4);
    CHECK(narrow.low == 0.5);
    CHECK(narrow.high == 0.5);
  }
  SECTION("1..20: close to mean ± 1.96 σ/√n") {
    std::vector<double> x;
    for (int i = 1; i <= 20; ++i) x.push_back(i);
    // Population variance (n² − 1)/12 = 33.25; standard error √(33.25/20) = 1.2894.
    const double half = 1.959964 * std::sqrt(33.25 / 20.0);
    const Interval c = bootstrap_ci(x);
    // Monte Carlo error of a 2.5% quantile over 10000 resamples: about 0.035.
    CHECK(c.low == Approx(10.5 - half).margin(0.12));
    CHECK(c.high == Approx(10.5 + half).margin(0.12));
    SECTION("the same interval whatever the order, every time") {
      std::vector<double> y = x;
      std::reverse(y.begin(), y.end());
      std::swap(y[3], y[11]);
      const Interval d = bootstrap_ci(y);
      CHECK(d.low == c.low);
      CHECK(d.high == c.high);
    }
    SECTION("another generator seed moves it by Monte Carlo error only") {
      const Interval d = bootstrap_ci(x, 0.95, kBootstrapResamples, kBootstrapSeed + 1);
      CHECK(d.low != c.low);
      CHECK(d.low == Approx(c.low).margin(0.15));
    }
  }
}

TEST_CASE("statistics: across_seeds puts them together") {
  const AcrossSeedsStats s = across_seeds({1, 2, 3, 4});
  CHECK(s.mean == Approx(2.5));
  CHECK(s.iqm == Approx(2.5));
  CHECK(s.ci95.low >= 1.0);
  CHECK(s.ci95.low < 2.5);
  CHECK(s.ci95.high > 2.5);
  CHECK(s.ci95.high <= 4.0);
}

TEST_CASE("sweep: --grid values split at top-level commas") {
  const GridAxis a = parse_grid("agent.params.alpha=0.05,0.1,0.2");
  CHECK(a.key == "agent.params.alpha");
  CHECK(a.values == std::vector<std::string>{"0.05", "0.1", "0.2"});
  const GridAxis b = parse_grid("agent.params.hidden=[64,64],[256, 256]");
  CHECK(b.values == std::vector<std::string>{"[64,64]", "[256, 256]"});
  const GridAxis c = parse_grid("env.params.preset=\"a,b\",c");
  CHECK(c.values == std::vector<std::string>{"\"a,b\"", "c"});
  CHECK_THROWS_AS(parse_grid("agent.params.alpha"), UsageError);
  CHECK_THROWS_AS(parse_grid("agent.params.alpha=0.1,,0.2"), UsageError);
}

TEST_CASE("sweep: the cells are the product of the axes, the first slowest") {
  const auto cells = grid_cells({parse_grid("a=1,2,3"), parse_grid("b=x,y")});
  REQUIRE(cells.size() == 6);
  CHECK(cells[0].name == "cell-1");
  CHECK(cells[0].overrides[0].value == "1");
  CHECK(cells[0].overrides[1].value == "x");
  CHECK(cells[1].overrides[0].value == "1");
  CHECK(cells[1].overrides[1].value == "y");
  CHECK(cells[5].overrides[0].value == "3");
  CHECK(cells[5].overrides[1].value == "y");
  CHECK(grid_cells({parse_grid("a=1,2,3,4,5,6,7,8,9,10")})[0].name == "cell-01");
  CHECK_THROWS_AS(grid_cells({parse_grid("a=1"), parse_grid("a=2")}), UsageError);
}
