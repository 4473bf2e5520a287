% Reliability: two types, three factors (constant, exponential, Weibull), small time domains.
include "redplan.mzn";
array[1..2] of var 0..2: n;
var 0..3: ts;
var 4..6: te;
var 0..1000: r;
constraint te - ts >= 2;
constraint redplan_reliability(n, ts, te, r,
  [1, 0,  1, 1,  0, 2], [1, 1, 2], [0, 1, 2],
  [0.1, 0.0, 0.0], [0.0, 0.05, 0.0], [1.0, 1.0, 8.0], [1.0, 1.0, 1.5], 1000);
solve satisfy;
output ["\(n) \(ts) \(te) \(r)\n"];
