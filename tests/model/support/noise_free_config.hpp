#pragma once
// The model configuration of the model's deterministic tests.

#include "crossplan/model/model_config.hpp"

namespace crossplan::model::testing {

// Table 1 without the others' acceleration noise (σ_ω = 0): their IDM output is deterministic.
inline ModelConfig noise_free_config() {
  ModelConfig c;
  c.sigma_omega_mps2 = 0.0;
  return c;
}

}  // namespace crossplan::model::testing
