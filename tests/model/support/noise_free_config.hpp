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

// The same with Table 1's IDM following for the others (model.others_follow_krauss = 0), for
// tests whose oracle is the IDM's closed form (its interaction term, its -9 m/s² floor).
inline ModelConfig idm_noise_free_config() {
  ModelConfig c = noise_free_config();
  c.others_follow_krauss = 0;
  return c;
}

}  // namespace crossplan::model::testing
