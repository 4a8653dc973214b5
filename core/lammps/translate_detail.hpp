// SPDX-License-Identifier: MIT
// Internals of the LAMMPS translator shared by translate_params.cpp (numbers, refusals) and
// translate_deck.cpp (the input text). Not part of the public API.
#pragma once
#include <string>
#include <vector>

#include "core/lammps/translate.hpp"
#include "core/system/system.hpp"

namespace demcheck::lammps_detail {

struct Derived {
  LammpsParameters params;
  std::vector<std::string> notes;
  bool exact = true;
  bool same_time_scheme = true;  // the core's scheme is LAMMPS's, or no dashpot makes them equal
};

// The pair and wall coefficients of the scene's contact model, over the effective masses its
// contacts can have; refusals (TranslateError) for what LAMMPS cannot express, approximations
// (allow_approximate) recorded in notes.
Derived derive_parameters(const Scene& scene, const System& sys, const TranslateOptions& opt);

// Refuses walls, drives and settings the input cannot express (TranslateError naming the key).
void check_expressible(const Scene& scene, const System& sys);

// "%.17g": every double is written so that LAMMPS reads back the same bits.
std::string num(double x);

}  // namespace demcheck::lammps_detail
