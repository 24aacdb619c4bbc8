// The critical values of env.model_step's chi-square test, against values
// computed independently (df 1: erfc; df 3: erfc plus its closed form).
#include <catch2/catch.hpp>

#include "model_step.hpp"

using rl::host::check::chi_square_critical;
using rl::host::check::chi_square_survival;

TEST_CASE("model check: chi-square critical values for the stated false-alarm rate") {
  CHECK(chi_square_critical(1, 1e-6) == Approx(23.928127).epsilon(1e-6));
  CHECK(chi_square_critical(1, 5e-7) == Approx(25.263821).epsilon(1e-6));
  CHECK(chi_square_critical(3, 1e-6 / 36) == Approx(38.035650).epsilon(1e-6));
  for (unsigned df : {1u, 2u, 5u, 20u, 100u})
    for (double alpha : {1e-3, 1e-6, 1e-9})
      CHECK(chi_square_survival(df, chi_square_critical(df, alpha)) == Approx(alpha).epsilon(1e-6));
}
