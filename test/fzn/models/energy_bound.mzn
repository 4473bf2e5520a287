% Energy bound: three agents (one without power), horizon 0..6.
include "redplan.mzn";
array[1..3] of var bool: used;
var 0..6: h;
var 0..100: e;
constraint redplan_energy_bound(used, h, e, [100.5, 50.0, 0.0], 0.01);
solve satisfy;
output ["\(used) \(h) \(e)\n"];
