% Leg timing of gap 1 with start groups: three agents start at location 0; agents 1 and 3 start
% docked (start group 0), agent 2 on its own. Leaving together, 1 and 3 are one coalition (no
% reconfiguration), 2 with either of them is two; the gap straddles every threshold.
include "redplan.mzn";
array[1..3, 0..2] of var 0..2: pos;
constraint pos[1, 0] = 0 /\ pos[2, 0] = 0 /\ pos[3, 0] = 0;
var {0, 499, 500, 699, 700, 999, 1000, 1399, 1400, 1500, 1800, 1999, 2000, 2199, 2200, 2400, 2600, 3000}: gap;
array[0..2] of var 0..6000: tau;
constraint tau[0] = 0 /\ tau[1] in {0, 600, 1500} /\ tau[2] = tau[1] + gap;
constraint redplan_leg_timing(array1d(pos), gap, tau, 1, 3, [0, 1, 2], [1, 1, 0],
  [0, 500, 1000, 500, 0, 700, 1000, 700, 0,
   0, 1000, 2000, 1000, 0, 1400, 2000, 1400, 0,
   0, 0, 0, 0, 0, 0, 0, 0, 0], 600.0, 100.0, 0, [0, -1, 0]);
solve satisfy;
output ["\(pos) \(gap) \(tau)\n"];
