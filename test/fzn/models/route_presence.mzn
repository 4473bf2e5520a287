% Route presence: one agent, four layers, two requirements at locations 1 and 2 on layers 1..2
% and 2..3 (they conflict at layer 2).
include "redplan.mzn";
array[1..2] of var bool: x;
array[1..4] of var 0..2: pos;
constraint pos[1] = 0;
constraint redplan_route_presence(x, pos, [1, 2], [1, 2], [2, 3]);
solve satisfy;
output ["\(x) \(pos)\n"];
