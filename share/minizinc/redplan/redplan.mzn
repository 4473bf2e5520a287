% SPDX-License-Identifier: BSD-3-Clause
% redplan's global constraints for MiniZinc (docs/embedding.md, "MiniZinc").
% This directory is the solver library of fzn-redplan (share/minizinc/solvers/redplan.msc):
% the predicates below have no body, so MiniZinc emits them as FlatZinc calls that fzn-redplan
% posts as redplan's propagators. For any other solver, put decomposition/ on the include path
% (minizinc -I <prefix>/share/minizinc/redplan/decomposition): it defines the same predicates in
% plain MiniZinc.
%
% Data layouts (FlatZinc carries no strings, so the organisation model arrives as tables):
%   tables are flat arrays, row-major; "rows x |n|" means row r, column m at index r*|n|+m+1.

% Composition support of one requirement: for every row r,
%   sum_m coef[r, m] * n[m] >= bound[r]  (at_least[r] != 0)   or   <= bound[r]  (at_least[r] = 0).
% n: agents of each type; coef: rows x |n|; bound, at_least: one per row.
predicate redplan_composition_support(array[int] of var int: n, array[int] of int: coef,
                                      array[int] of int: bound, array[int] of int: at_least);

% Transport capacity of one leg between two consecutive layers: agent a goes from[a] -> to[a]
% (locations 0..locations-1); for every dimension d and every ordered pair l != l',
%   sum_a demand[d, a] [from[a] = l /\ to[a] = l'] <= sum_a capacity[d, a] [from[a] = l /\ to[a] = l'].
% demand, capacity: dimensions x |from|.
predicate redplan_transport_capacity(array[int] of var int: from, array[int] of var int: to,
                                     int: locations, array[int] of int: demand,
                                     array[int] of int: capacity);

% Functional reliability of a composition over [ts, te]:
%   r = floor(resolution * prod_i rsub(required[i], avail_i, S_i(ts, te)))
% with avail_i = sum_m per_type[i, m] * n[m], rsub(q, a, s) = 1 - (1 - s^q)^(a/q) if a >= q else 0,
% and the survival of one instance S_i: kind 0 constant (1 - p[i]), kind 1 exponential
% exp(-lambda[i] (te - ts)), kind 2 Weibull exp((ts/eta[i])^beta[i] - (te/eta[i])^beta[i]).
% per_type: factors x |n|; required, kind, p, lambda, eta, beta: one per factor.
predicate redplan_reliability(array[int] of var int: n, var int: ts, var int: te, var int: r,
                              array[int] of int: per_type, array[int] of int: required,
                              array[int] of int: kind, array[int] of float: p,
                              array[int] of float: lambda, array[int] of float: eta,
                              array[int] of float: beta, int: resolution);

% Energy term: e = floor(scale * (sum_a power[a] * used[a]) * h + 1e-7), power >= 0, scale >= 0.
predicate redplan_energy_bound(array[int] of var bool: used, var int: h, var int: e,
                               array[int] of float: power, float: scale);

% Route presence of one agent: x[r] (it serves requirement r) implies that its position at every
% layer first[r]..last[r] (0-based layers: pos[first[r] + 1] .. pos[last[r] + 1]) is location[r].
predicate redplan_route_presence(array[int] of var bool: x, array[int] of var int: pos,
                                 array[int] of int: location, array[int] of int: first,
                                 array[int] of int: last);

% Leg timing of gap `layer` (between layers layer and layer+1, 0-based): for every group of agents
% making the same leg l -> l' (pos[a, layer] = l != l' = pos[a, layer + 1]), with
%   travel = max over its mobile members of travel[agent_type[a], l, l'] and
%   rho    = (if the members arrived in more than one coalition:
%             ceil(coalition_seconds * #coalitions + agent_seconds * |group|) else 0),
% the leg departs at max(tau_layer, arrival of its last member + rho) and then travels:
%   gap >= travel  and  tau[layer + 1] >= arrival + rho + travel for every member,
% where a member's arrival is the time of the layer its last move ended at (layer 0 if it never
% moved), and a coalition is the set of members whose last move before the layer was the same leg
% in the same gap (members that never moved are coalitions of their own). upstream != 0 selects
% MoreOrg's sum, which for these groups is the same number.
% pos: agents x (layer + 2), agent-major; tau: the layer times 0..layer+1 (gap = tau[layer + 1] -
% tau[layer] is the caller's); agent_type: per agent, 0-based; mobile: per agent, 0/1;
% travel: types x locations x locations [s], row-major.
predicate redplan_leg_timing(array[int] of var int: pos, var int: gap, array[int] of var int: tau,
                             int: layer, int: locations,
                             array[int] of int: agent_type, array[int] of int: mobile,
                             array[int] of int: travel, float: coalition_seconds,
                             float: agent_seconds, int: upstream);
% The same with start groups: agents with the same start_group[a] >= 0 start docked (one
% coalition while none of them has moved); -1: a start stay is a coalition of its own.
predicate redplan_leg_timing(array[int] of var int: pos, var int: gap, array[int] of var int: tau,
                             int: layer, int: locations,
                             array[int] of int: agent_type, array[int] of int: mobile,
                             array[int] of int: travel, float: coalition_seconds,
                             float: agent_seconds, int: upstream, array[int] of int: start_group);
