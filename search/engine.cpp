// SPDX-License-Identifier: BSD-3-Clause
// The non-template part of engine assembly: SearchOptions -> Gecode::Search::Options.
#include "search/engine.hpp"

namespace redplan::search {

Gecode::Search::Options gecodeOptions(const SearchOptions& opts, LimitStop* stop) {
  Gecode::Search::Options o;
  o.threads = static_cast<double>(opts.threads);
  o.c_d = static_cast<unsigned int>(opts.commitDistance);
  o.a_d = static_cast<unsigned int>(opts.adaptiveDistance);
  o.nogoods_limit = static_cast<unsigned int>(opts.nogoodsLimit);
  o.stop = stop;
  o.clone = true;  // engines work on their own copy; the caller keeps the root
  return o;
}

}  // namespace redplan::search
