% Leg timing of gap 1 (layers 1 -> 2): two rovers of different speeds and one payload, three
% locations, start positions fixed; the gap ranges over a set that straddles every threshold.
include "redplan.mzn";
array[1..3, 0..2] of var 0..2: pos;
constraint pos[1, 0] = 0 /\ pos[2, 0] = 0 /\ pos[3, 0] = 1;
var {0, 499, 500, 699, 700, 1000, 1399, 1400, 1500, 1800, 1999, 2000, 2199, 2200, 2400, 2600, 3000}: gap;
% Layer times: tau_1 either before or after the reconfiguration of agents waiting since time 0.
array[0..2] of var 0..6000: tau;
constraint tau[0] = 0 /\ tau[1] in {0, 600, 1500} /\ tau[2] = tau[1] + gap;
constraint redplan_leg_timing(array1d(pos), gap, tau, 1, 3, [0, 1, 2], [1, 1, 0],
  [0, 500, 1000, 500, 0, 700, 1000, 700, 0,
   0, 1000, 2000, 1000, 0, 1400, 2000, 1400, 0,
   0, 0, 0, 0, 0, 0, 0, 0, 0], 600.0, 100.0, 0);
solve satisfy;
output ["\(pos) \(gap) \(tau)\n"];
