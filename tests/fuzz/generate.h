// The differential fuzzer's random programs (calls.h's form, one call a
// line): a scene within lightlab's GL, the same for a seed on every machine.
#pragma once

#include "calls.h"

#include <vector>

namespace fuzz {

// The program of seed: a view, global state, lights, and one to four
// objects (solids, glBegin/glEnd primitives, quadrics) under random
// transforms, materials and per-fragment state; the values on a 1/64 grid,
// so that C and the player read them alike.
std::vector<Call> generate(unsigned seed);

// generate(seed) with invalid calls put in at random places, each followed
// by glGetError, and the state read back in the middle and at the end.
std::vector<Call> generate_with_errors(unsigned seed);

}  // namespace fuzz
