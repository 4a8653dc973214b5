// SPDX-License-Identifier: MIT
// Checkpoint and restart: everything a run's next step depends on, so that N steps, a checkpoint
// and a resumed run of N more steps are bit-identical to 2N steps in one go. The static part of a
// System (radii, masses, groups, contact model, force terms) is rebuilt from the scene text stored
// in the file; the state written is: time, step and the dt epoch; the Lees-Edwards offset; x, v,
// omega, f, torque and the previous step's f and torque of every particle; the glued groups'
// velocity, force and height; the plane walls' position, velocity and force; the Verlet list
// (pairs, reference positions, image offset travelled, build count) with the pair tangential
// histories; the wall tangential histories. HDF5, written to a temporary name and renamed.
#pragma once
#include <string>
#include <vector>

#include "core/system/system.hpp"

namespace demcheck {

// `sampler`: the run's contact stress sums since its last frame (StressSampler::state; empty: none).
void write_checkpoint(const std::string& path, const std::string& scene_text, const System& s,
                      const std::vector<double>& sampler = {});
// The scene text a checkpoint was written with (to rebuild the static part). Throws IoError.
std::string checkpoint_scene_text(const std::string& path);
// The contact stress sums write_checkpoint stored (empty when it stored none). Throws IoError.
std::vector<double> checkpoint_sampler_state(const std::string& path);
// Overwrites the dynamic state of `s` (built from the checkpoint's scene) with the checkpoint's.
// Throws IoError when the file does not match the system (particle, group or wall counts).
void restore_checkpoint(const std::string& path, System& s);

}  // namespace demcheck
