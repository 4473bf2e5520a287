% Transport capacity: a carrier (capacity 2 units, 1 bulky) and three payloads (1 unit each, two
% bulky) between two locations; every combination of moves is enumerated.
include "redplan.mzn";
array[1..4] of var 0..1: from;
array[1..4] of var 0..1: to;
constraint redplan_transport_capacity(from, to, 2, [0, 1, 1, 1,  0, 1, 1, 0], [2, 0, 0, 0,  1, 0, 0, 0]);
solve satisfy;
output ["\(from) \(to)\n"];
