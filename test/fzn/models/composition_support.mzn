% Composition support: 2 types, rows 2 n1 + n2 >= 3 and n1 + n2 <= 3.
include "redplan.mzn";
array[1..2] of var 0..3: n;
constraint redplan_composition_support(n, [2, 1, 1, 1], [3, 3], [1, 0]);
solve satisfy;
output ["\(n)\n"];
