% SPDX-License-Identifier: BSD-3-Clause
% Plain-MiniZinc definitions of redplan's globals (declarations and layouts: ../redplan.mzn),
% for solvers other than fzn-redplan: minizinc -I <prefix>/share/minizinc/redplan/decomposition.
% Composition support and transport capacity are exact integer decompositions. Reliability and
% energy need real arithmetic (exp, powers, a product): they use float variables, so a solver
% must support floats (Gecode does), and the floor is taken with a 1e-7 margin like the
% propagators; at a boundary value the two can differ by one unit of resolution.

predicate redplan_composition_support(array[int] of var int: n, array[int] of int: coef,
                                      array[int] of int: bound, array[int] of int: at_least) =
  let { int: m = length(n);
        array[int] of var int: x = array1d(n);
        array[int] of int: c = array1d(coef);
        array[int] of int: b = array1d(bound);
        array[int] of int: ge = array1d(at_least);
        constraint assert(length(c) = m * length(b) /\ length(ge) = length(b),
                          "redplan_composition_support: coef must be rows x |n|, at_least one per row"); }
  in forall (r in index_set(b)) (
       let { var int: s = sum (j in 1..m where c[(r - 1) * m + j] != 0) (c[(r - 1) * m + j] * x[j]) }
       in if ge[r] != 0 then s >= b[r] else s <= b[r] endif);

predicate redplan_transport_capacity(array[int] of var int: from, array[int] of var int: to,
                                     int: locations, array[int] of int: demand,
                                     array[int] of int: capacity) =
  let { int: A = length(from);
        array[int] of var int: f = array1d(from);
        array[int] of var int: t = array1d(to);
        array[int] of int: dm = array1d(demand);
        array[int] of int: cp = array1d(capacity);
        int: D = if A = 0 then 0 else length(dm) div A endif;
        constraint assert(length(to) = A /\ length(cp) = length(dm) /\ (A = 0 \/ length(dm) mod A = 0),
                          "redplan_transport_capacity: to must match from, demand and capacity dimensions x |from|"); }
  in forall (d in 1..D, l in 0..locations - 1, l2 in 0..locations - 1 where l != l2) (
       sum (a in 1..A where dm[(d - 1) * A + a] != 0) (dm[(d - 1) * A + a] * bool2int(f[a] = l /\ t[a] = l2))
       <= sum (a in 1..A where cp[(d - 1) * A + a] != 0) (cp[(d - 1) * A + a] * bool2int(f[a] = l /\ t[a] = l2)));

% ln(x) as a variable declared in [lo, hi] (lo, hi a little wider than the exact range, so that
% outward rounding cannot empty it). MiniZinc 2.6 declares the result of float_ln without bounds
% (they become float_le constraints), so a linear term over it would be unbounded in the
% FlatZinc, and Gecode's float linear refuses it ("Float::linear: Number out of limits"). Two
% inequalities define nothing, so this variable keeps its domain and every term over it is
% bounded. (Only here: a variable that defines nothing is one more for the solver to branch on.)
function var float: redplan_ln_within(var float: x, float: lo, float: hi) =
  let { var lo..hi: y; constraint ln(x) <= y /\ ln(x) >= y; } in y;

% A float in [0, 1] (probabilities): bounding every intermediate keeps float solvers finite.
function var 0.0..1.0: redplan_unit(var float: x) = let { var 0.0..1.0: y; constraint y = x; } in y;

% min(0, x) on a bounded variable: exp of it never overflows (the hazard of te is at least that of ts).
function var float: redplan_nonpositive(var float: x) =
  let { var (if has_bounds(x) then min(0.0, lb(x)) else -1e9 endif)..0.0: y = min(x, 0.0); } in y;

% Survival of one instance over [ts, te] (kind 0 constant, 1 exponential, 2 Weibull).
% Bounded to [0, 1]: float solvers need finite domains for exp and products.
function var float: redplan_survival(int: kind, float: p, float: lambda, float: eta, float: beta,
                                     var int: ts, var int: te) =
  let { var 0.0..1.0: s;
        constraint if kind = 0 then s = 1.0 - p
                   elseif kind = 1 then s = redplan_unit(exp(-lambda * int2float(max(0, te - ts))))
                   else s = redplan_unit(exp(redplan_nonpositive(redplan_weibull_hazard(ts, eta, beta)
                                                                 - redplan_weibull_hazard(te, eta, beta))))
                   endif; }
  in s;

% (t / eta)^beta for t >= 0, as a float (0 at t = 0, where ln is undefined). Every intermediate
% is computed at the root on a bounded variable (tp = max(t, 1)), then selected by t = 0.
function var float: redplan_weibull_hazard(var int: t, float: eta, float: beta) =
  if is_fixed(t) then (if fix(t) <= 0 then 0.0 else pow(int2float(fix(t)) / eta, beta) endif)
  else
  let { int: lo = max(1, lb(t)); int: hi = max(1, ub(t));
        var lo..hi: tp = max(t, 1);
        % domains widened by a little so that rounding of ln/exp never makes them inconsistent
        var float: lt = redplan_ln_within(int2float(tp) / eta, ln(int2float(lo) / eta) - 1e-9, ln(int2float(hi) / eta) + 1e-9);
        float: hmax = pow(int2float(hi) / eta, beta) * (1.0 + 1e-9) + 1e-9;
        var 0.0..hmax: hz = exp(beta * lt);
        var 0.0..hmax: h;
        constraint (t = 0 -> h = 0.0) /\ (t > 0 -> h = hz); }
  in h
  endif;

% x^k for a probability x and an integer k >= 0, by products (Gecode has no float_pow).
function var 0.0..1.0: redplan_ipow(var 0.0..1.0: x, int: k) =
  if k = 0 then 1.0 elseif k = 1 then x else redplan_unit(x * redplan_ipow(x, k - 1)) endif;

% x^e for a probability x and a real e > 0: exp(e ln x), with x floored at 1e-12 so ln stays
% finite (the error is below 1e-12^e).
function var 0.0..1.0: redplan_fpow(var 0.0..1.0: x, float: e) =
  let { var 1e-12..1.0: xp = max(x, 1e-12);
        var float: lx = redplan_ln_within(xp, ln(1e-12) * (1.0 + 1e-9), 1e-9); }
  in redplan_unit(exp(e * lx));

% Product of probabilities, each partial product bounded to [0, 1].
function var 0.0..1.0: redplan_product(array[int] of var 0.0..1.0: x) =
  let { array[int] of var 0.0..1.0: y = array1d(x); int: k = length(y); }
  in if k = 1 then y[1] else redplan_unit(y[k] * redplan_product(y[1..k-1])) endif;

predicate redplan_reliability(array[int] of var int: n, var int: ts, var int: te, var int: r,
                              array[int] of int: per_type, array[int] of int: required,
                              array[int] of int: kind, array[int] of float: p,
                              array[int] of float: lambda, array[int] of float: eta,
                              array[int] of float: beta, int: resolution) =
  let { int: T = length(n);
        array[int] of var int: x = array1d(n);
        array[int] of int: pt = array1d(per_type);
        array[int] of int: q = array1d(required);
        int: F = length(q);
        constraint assert(length(pt) = F * T, "redplan_reliability: per_type must be factors x |n|");
        array[1..F] of var 0.0..1.0: factor = [
          let { var int: avail = sum (m in 1..T where pt[(i - 1) * T + m] != 0) (pt[(i - 1) * T + m] * x[m]);
                var float: s = redplan_survival(array1d(kind)[i], array1d(p)[i], array1d(lambda)[i],
                                                array1d(eta)[i], array1d(beta)[i], ts, te);
                var 0.0..1.0: fail1 = 1.0 - redplan_ipow(s, q[i]); }
          in if ub(avail) < q[i] then 0.0
             else let { int: lo = max(q[i], lb(avail));
                        % rsub at every possible count, computed outside the implications (root
                        % context) so that each power is a bounded float.
                        array[int] of var 0.0..1.0: at = [1.0 - if k mod q[i] = 0 then redplan_ipow(fail1, k div q[i])
                                                                 else redplan_fpow(fail1, int2float(k) / int2float(q[i])) endif
                                                          | k in lo..ub(avail)];
                        var 0.0..1.0: v;
                        constraint (avail < q[i] -> v = 0.0);
                        constraint forall (k in lo..ub(avail)) (avail = k -> v = at[k - lo + 1]); }
                  in v
             endif
        | i in 1..F];
        var 0.0..1.0: R = if F = 0 then 1.0 else redplan_product(factor) endif; }
  in int2float(r) <= int2float(resolution) * R + 1e-7 /\
     int2float(r) + 1.0 > int2float(resolution) * R + 1e-7;

predicate redplan_energy_bound(array[int] of var bool: used, var int: h, var int: e,
                               array[int] of float: power, float: scale) =
  let { array[int] of var bool: u = array1d(used);
        array[int] of float: w = array1d(power);
        constraint assert(length(w) = length(u), "redplan_energy_bound: power must have one entry per agent");
        var float: watts = sum (a in index_set(u) where w[a] != 0.0) (w[a] * bool2float(u[a]));
        var float: v = scale * watts * int2float(h) + 1e-7; }
  in int2float(e) <= v /\ int2float(e) + 1.0 > v;

predicate redplan_route_presence(array[int] of var bool: x, array[int] of var int: pos,
                                 array[int] of int: location, array[int] of int: first,
                                 array[int] of int: last) =
  let { array[int] of var bool: b = array1d(x);
        array[int] of var int: p = array1d(pos);
        array[int] of int: loc = array1d(location);
        array[int] of int: f = array1d(first);
        array[int] of int: l = array1d(last); }
  in forall (r in index_set(b)) (b[r] -> forall (k in f[r]..l[r]) (p[k + 1] = loc[r]));

predicate redplan_leg_timing(array[int] of var int: pos, var int: gap, array[int] of var int: tau,
                             int: layer, int: locations,
                             array[int] of int: agent_type, array[int] of int: mobile,
                             array[int] of int: travel, float: coalition_seconds,
                             float: agent_seconds, int: upstream) =
  redplan_leg_timing(pos, gap, tau, layer, locations, agent_type, mobile, travel, coalition_seconds,
                     agent_seconds, upstream, [-1 | a in index_set(agent_type)]);

predicate redplan_leg_timing(array[int] of var int: pos, var int: gap, array[int] of var int: tau,
                             int: layer, int: locations,
                             array[int] of int: agent_type, array[int] of int: mobile,
                             array[int] of int: travel, float: coalition_seconds,
                             float: agent_seconds, int: upstream, array[int] of int: start_group) =
  let { int: A = length(agent_type);
        array[int] of int: sg = array1d(start_group);
        constraint assert(length(sg) = A, "redplan_leg_timing: start_group must have one entry per agent");
        array[int] of var int: t = array1d(tau);   % layer times 0..layer+1 at t[1..layer+2]
        constraint assert(length(t) = layer + 2, "redplan_leg_timing: tau must hold the layer times 0..layer+1");
        int: W = layer + 2;   % positions per agent
        int: L = locations;
        array[int] of var int: p = array1d(pos);
        array[int] of int: ty = array1d(agent_type);
        array[int] of int: mob = array1d(mobile);
        array[int] of int: tt = array1d(travel);
        constraint assert(length(p) = A * W, "redplan_leg_timing: pos must be agents x (layer + 2)");
        % Coalition key of agent a at the layer: the code of its last move before it, or its start
        % key: -a, or -A - 1 - g for the agents of start group g (below every agent's own key).
        array[1..A] of var int: key = [
          let { array[int] of var int: q = [p[(a - 1) * W + j + 1] | j in 0..layer]; }
          in redplan_last_move_key(q, layer, L, if sg[a] >= 0 then -A - 1 - sg[a] else -a endif)
        | a in 1..A];
        % When agent a last arrived: the time of the layer its last move ended at (layer 0 if none).
        array[1..A] of var int: arrived = [
          let { array[int] of var int: q = [p[(a - 1) * W + j + 1] | j in 0..layer]; }
          in redplan_last_arrival(q, layer, t)
        | a in 1..A]; }
  in forall (l in 0..L - 1, l2 in 0..L - 1 where l != l2) (
       let { array[1..A] of var bool: member = [p[(a - 1) * W + layer + 1] = l /\ p[(a - 1) * W + layer + 2] = l2 | a in 1..A];
             var int: size = sum (a in 1..A) (bool2int(member[a]));
             var int: coalitions = sum (a in 1..A) (bool2int(member[a] /\
                                     forall (b in 1..a - 1) (not (member[b] /\ key[b] = key[a]))));
             var int: slowest = max ([0] ++ [bool2int(member[a]) * tt[ty[a] * L * L + l * L + l2 + 1]
                                             | a in 1..A where mob[a] != 0]);
             var int: rho; 
             constraint rho = if coalitions > 1
                              then redplan_ceil_seconds(coalition_seconds, coalitions, agent_seconds, size)
                              else 0 endif; }
       % The leg departs at max(tau_k, last member's arrival + rho), then travels.
       in gap >= slowest /\ forall (a in 1..A) (member[a] -> t[layer + 2] >= arrived[a] + rho + slowest));

% The key of the last move among positions q[1..k+1] (layers 0..k) before layer k: the move in
% gap j (q[j+1] != q[j+2]) as (j * L + from) * L + to, latest first; `none` if it never moved.
function var int: redplan_last_move_key(array[int] of var int: q, int: k, int: L, int: none) =
  if k = 0 then none
  else let { int: j = k - 1; }
       in if q[j + 1] != q[j + 2] then (j * L + q[j + 1]) * L + q[j + 2]
          else redplan_last_move_key(q, k - 1, L, none) endif
  endif;

% The time of the layer at which the positions q[1..k+1] (layers 0..k) last changed, t[1] if never.
function var int: redplan_last_arrival(array[int] of var int: q, int: k, array[int] of var int: t) =
  if k = 0 then t[1]
  else let { int: j = k - 1; }
       in if q[j + 1] != q[j + 2] then t[j + 2] else redplan_last_arrival(q, k - 1, t) endif
  endif;

% ceil(ta * c + tb * n) for integral ta, tb (the TransTerrA values) in integer arithmetic.
function var int: redplan_ceil_seconds(float: ta, var int: c, float: tb, var int: n) =
  let { constraint assert(ta = int2float(floor(ta)) /\ tb = int2float(floor(tb)),
                          "redplan_leg_timing decomposition: reconfiguration seconds must be integers"); }
  in floor(ta) * c + floor(tb) * n;
