// SPDX-License-Identifier: BSD-3-Clause
// Compile check, no test case: search/lns.hpp is self-contained. This translation unit includes
// it first, so test_search does not build if the header relies on being included by engine.hpp.
#include "search/lns.hpp"
