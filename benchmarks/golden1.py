#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The corpus CVRP conversion test-golden1.xml (40 customers of Golden_1, 800 Commodity agents,
10 Vehicles; issue 11 item 5). The file as written has no Vehicle velocity, so redplan rejects it;
this script derives two missions from it in a temporary directory (nothing of the corpus is
copied into the repository) and solves each under /usr/bin/time:

  velocity   the file plus <override> Vehicle nominalVelocity = 1 m/s (travel seconds = metres);
  variant    velocity, without the 40 Commodity max-access constraints (under the semantics they
             make the mission infeasible: a customer needing 10 commodities sees 10 arrivals),
             and with t-init-1 < t-end-0, so the end requirement (10 Vehicles back at the depot)
             is a task and not read as a second start requirement.

It builds two plans of the variant by hand (ten vehicles with four customers each; the CVRP-optimal
two arcs of twenty) and checks them with `redplan verify`. It also computes the CVRP optimum of the same 40 customers (all on a circle of radius 30 around
the depot): a lower bound from the shortest customer-to-customer and depot distances, and the best
split of the circle into two arcs (a feasible CVRP solution); the corpus has no best known solution
for this 40-customer subset (vrp-bks.csv lists Golden_1 with its 240 customers).

Usage: benchmarks/golden1.py [BUILD_DIR]   environment: CORPUS=../shared/corpus TIME_LIMIT=60
  MAX_SIZE (model.max-size for the runs, default: the option's default) OUT=benchmarks/results/golden1
"""
import csv
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

VRP = "http://www.rock-robotics.org/2017/11/vrp#"
SCHEMA = "http://www.rock-robotics.org/2014/01/om-schema#"


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def derive(text, variant):
    override = ("    <override>\n      <subject>{}Vehicle</subject>\n      <property>{}nominalVelocity</property>\n"
                "      <value>1</value>\n    </override>\n  </overrides>").format(VRP, SCHEMA)
    text = text.replace("  </overrides>", override, 1)
    if variant:
        text, n = re.subn(r"\s*<max-access value=\"1\">\s*<model>" + re.escape(VRP) +
                          r"Commodity</model>\s*<requirements>[^<]*</requirements>\s*</max-access>", "", text)
        assert n == 40, n
        end = '      <lessThan lval="t-end-0" rval="t-end-1"/>'
        assert end in text
        text = text.replace(end, end + '\n      <lessThan lval="t-init-1" rval="t-end-0"/>', 1)
    return text


def read_vrp(vrp_file):
    """(header, coordinates, demands, depot) of a CVRPLIB-style file with a depot by coordinates."""
    head, coords, demand, depot = {}, {}, {}, None
    section = None
    with open(vrp_file) as f:
        for line in f:
            line = line.strip()
            if not line or line == "EOF":
                continue
            if line.endswith("_SECTION"):
                section = line
                continue
            if ":" in line and section is None:
                k, v = line.split(":", 1)
                head[k.strip()] = v.strip()
                continue
            parts = line.split()
            if section == "NODE_COORD_SECTION":
                coords[int(parts[0])] = (float(parts[1]), float(parts[2]))
            elif section == "DEMAND_SECTION":
                demand[int(parts[0])] = int(parts[1])
            elif section == "DEPOT_SECTION" and parts[0] != "-1" and depot is None:
                depot = (float(parts[0]), float(parts[1]))
    return head, coords, demand, depot


def cvrp_bounds(vrp_file):
    """(lower bound, best two-arc solution, routes needed) of the CVRP on the .vrp file's customers."""
    head, coords, demand, depot = read_vrp(vrp_file)
    cap, limit = float(head["CAPACITY"]), float(head.get("DISTANCE", "inf"))
    nodes = sorted(coords)
    d = lambda a, b: math.dist(a, b)
    rmin = min(d(depot, coords[i]) for i in nodes)
    cmin = min(d(coords[i], coords[j]) for i in nodes for j in nodes if i < j)
    k = math.ceil(sum(demand.values()) / cap)
    assert 2 * rmin > cmin  # then more routes never lower the bound: 2 k rmin + (n - k) cmin grows with k
    lower = 2 * k * rmin + (len(nodes) - k) * cmin
    # Two arcs of consecutive customers in angular order, every rotation and split.
    order = sorted(nodes, key=lambda i: math.atan2(coords[i][1] - depot[1], coords[i][0] - depot[0]))
    n = len(order)

    def route(seq):
        pts = [depot] + [coords[i] for i in seq] + [depot]
        return sum(d(pts[i], pts[i + 1]) for i in range(len(pts) - 1)), sum(demand[i] for i in seq)

    best = math.inf
    for s in range(n):
        rot = order[s:] + order[:s]
        for cut in range(1, n):
            (c1, q1), (c2, q2) = route(rot[:cut]), route(rot[cut:])
            if q1 <= cap and q2 <= cap and c1 <= limit and c2 <= limit:
                best = min(best, c1 + c2)
    return lower, best, k


def locations(mission_text):
    root = ET.fromstring(mission_text)
    return {l.findtext("id"): (float(l.findtext("x")), float(l.findtext("y"))) for l in root.iter("location")
            if l.findtext("x") is not None}


def solve(redplan, name, text, work, limit, max_size):
    mission, plan = os.path.join(work, name + ".xml"), os.path.join(work, name + ".plan.json")
    with open(mission, "w") as f:
        f.write(text)
    cmd = ["/usr/bin/time", "-f", "MAXRSS %M", redplan, "solve", mission, "--time-limit", str(limit), "--seed", "1",
           "--json", "--out", plan]
    if max_size is not None:
        cmd += ["--model.max-size", str(max_size)]
    t = run(cmd)
    out = json.loads(t.stdout) if t.stdout.strip().startswith("{") else {}
    rss = re.search(r"MAXRSS (\d+)", t.stderr)
    search = out.get("search", {})
    row = {"mission": name, "time_limit": limit, "exit": t.returncode, "status": out.get("status", ""),
           "elapsed_s": round(search.get("elapsed", 0), 2), "time_to_first_s": search.get("time_to_first") or "-",
           "nodes": search.get("nodes", ""), "peak_mb": round(int(rss.group(1)) / 1024) if rss else "",
           "cost": "", "energy_kwh": "", "saf": "", "verified": "", "vehicle_distance_m": "",
           "note": next((l for l in t.stderr.splitlines() if "not solved" in l or "too-many-arrivals" in l), "")}
    if out.get("plan"):
        cost = out["plan"]["cost"]
        row.update(cost=cost["cost"], energy_kwh=cost["energy_kwh"], saf=cost["saf"])
        row["verified"] = run([redplan, "verify", mission, plan]).returncode == 0
        where = locations(text)
        row["vehicle_distance_m"] = round(sum(math.dist(where[leg["from"]], where[leg["to"]])
                                              for leg in out["plan"]["legs"]
                                              for c in leg.get("carriers", []) if c.startswith("Vehicle")), 3)
    return row


def witness(text, vrp_file, routes):
    """A plan of the variant built by hand: vehicle j loads the commodities of the customers in
    routes[j] at the depot, leaves when its reconfiguration is over (rho = t_a |CS| + t_b |GA|, every
    start agent its own coalition: 700 s x (1 + load)), drops each customer's demand there (the
    requirement lasts 1 s while the vehicle waits) and returns to the depot."""
    where = locations(text)
    demand = read_vrp(vrp_file)[2]
    times = {"t-init-0": 0.0, "t-init-1": 1.0}
    agents, legs, reqs, commodity = [], [], {}, {}
    next_commodity, back = 0, 0.0
    for j, seq in enumerate(routes):
        vehicle = f"Vehicle#{j}"
        load = [f"Commodity#{next_commodity + c}" for c in range(sum(demand[i] for i in seq))]
        next_commodity += len(load)
        t = 700.0 * (1 + len(load))
        stays = [{"location": "depot0", "arrival": 0.0, "departure": t}]
        here, aboard = "depot0", list(load)
        for c in load:
            commodity[c] = [{"location": "depot0", "arrival": 0.0, "departure": t}]
        for i in seq:
            arrive = t + math.dist(where[here], where[f"l{i}"])
            legs.append({"from": here, "to": f"l{i}", "departure": t, "arrival": arrive, "carriers": [vehicle],
                         "carried": list(aboard)})
            dropped, aboard = aboard[:demand[i]], aboard[demand[i]:]
            times[f"t{i}-0"], times[f"t{i}-1"] = arrive, arrive + 1.0
            reqs[i - 1] = dropped + [vehicle]
            t, here = arrive + 1.0, f"l{i}"
            stays.append({"location": here, "arrival": arrive, "departure": t})
            for c in dropped:
                commodity[c].append({"location": here, "arrival": arrive, "departure": None})
            for c in aboard:
                commodity[c].append({"location": here, "arrival": arrive, "departure": t})
        arrive = t + math.dist(where[here], where["depot0"])
        legs.append({"from": here, "to": "depot0", "departure": t, "arrival": arrive, "carriers": [vehicle], "carried": []})
        stays.append({"location": "depot0", "arrival": arrive, "departure": None})
        back = max(back, arrive)
        agents.append({"agent": vehicle, "type": VRP + "Vehicle", "route": stays})
    times["t-end-0"], times["t-end-1"] = back, back + 1.0
    routes_out = agents + [{"agent": c, "type": VRP + "Commodity", "route": r} for c, r in commodity.items()]
    vehicles = [f"Vehicle#{j}" for j in range(10)]
    requirements = [{"id": 40, "location": "depot0", "from": "t-init-0", "to": "t-init-1",
                     "agents": [f"Commodity#{c}" for c in range(800)] + vehicles, "satisfied": True},
                    {"id": 41, "location": "depot0", "from": "t-end-0", "to": "t-end-1", "agents": vehicles,
                     "satisfied": True}]
    requirements += [{"id": r, "location": f"l{r + 1}", "from": f"t{r + 1}-0", "to": f"t{r + 1}-1", "agents": a,
                      "satisfied": True} for r, a in sorted(reqs.items())]
    return {"format": "redplan-plan", "format_version": 1, "generator": "benchmarks/golden1.py",
            "options": {"min_activity_s": 0.0, "rho": "paper", "templ_compat": False, "allow_partial": False,
                        "alpha": 1.0, "beta": -100.0, "epsilon": -10.0, "e_max_kwh": None, "distance": "auto",
                        "leg_policy": "free"},
            "status": "feasible", "restrictions": [], "times": [{"timepoint": k, "time": v} for k, v in times.items()],
            "requirements": requirements, "agents": routes_out, "legs": legs}


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    redplan = os.path.join(build, "redplan")
    corpus = os.environ.get("CORPUS", "../shared/corpus")
    base = os.path.join(corpus, "templ/test/data/benchmarks/test-golden1")
    if not os.path.exists(base + ".xml"):
        raise SystemExit(f"golden1: {base}.xml not found (set CORPUS)")
    limit = int(os.environ.get("TIME_LIMIT", "60"))
    max_size = os.environ.get("MAX_SIZE")
    out = os.environ.get("OUT", "benchmarks/results/golden1")
    with open(base + ".xml") as f:
        text = f.read()
    lower, best, k = cvrp_bounds(base + ".vrp")
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for name, variant in (("velocity", False), ("variant", True)):
            print(f"golden1: solving {name} ({limit} s)", file=sys.stderr)
            rows.append(solve(redplan, name, derive(text, variant), work, limit, max_size))
        # Hand-built plans of the variant (not found by the solver), checked by `redplan verify`.
        variant = derive(text, True)
        mission = os.path.join(work, "variant.xml")
        with open(mission, "w") as f:
            f.write(variant)
        where = locations(variant)
        for name, routes in (("witness: 10 vehicles x 4 customers", [list(range(4 * j + 1, 4 * j + 5)) for j in range(10)]),
                             ("witness: CVRP-optimal 2 arcs of 20", [list(range(1, 21)), list(range(21, 41))])):
            plan = witness(variant, base + ".vrp", routes)
            path = os.path.join(work, "witness.plan.json")
            with open(path, "w") as f:
                json.dump(plan, f)
            v = run([redplan, "verify", mission, path])
            score = re.search(r"SAF (\S+), E (\S+) kWh.*cost (\S+)", v.stdout + v.stderr)
            rows.append({"mission": "variant, " + name, "time_limit": "", "exit": v.returncode, "status": "hand-built",
                         "elapsed_s": "", "time_to_first_s": "", "nodes": "", "peak_mb": "",
                         "cost": score.group(3) if score else "", "energy_kwh": score.group(2) if score else "",
                         "saf": score.group(1).rstrip(",") if score else "", "verified": v.returncode == 0,
                         "vehicle_distance_m": round(sum(math.dist(where[l["from"]], where[l["to"]]) for l in plan["legs"]), 3),
                         "note": ""})
    with open(out + ".csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    with open(out + ".md", "w") as f:
        f.write("# test-golden1 (issue 11 item 5)\n\n")
        f.write(f"`benchmarks/golden1.py {build}` (TIME_LIMIT={limit}{', MAX_SIZE=' + max_size if max_size else ''});"
                " missions derived from the corpus file as the script's header says.\n\n")
        f.write("| mission | status | exit | time to first plan [s] | elapsed [s] | nodes | peak RSS [MB] | cost | E [kWh] |"
                " SAF | verified | vehicle distance [m] |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            f.write("| {mission} | {status} | {exit} | {time_to_first_s} | {elapsed_s} | {nodes} | {peak_mb} | {cost} |"
                    " {energy_kwh} | {saf} | {verified} | {vehicle_distance_m} |\n".format(**r))
        for r in rows:
            if r["note"]:
                f.write(f"\n{r['mission']}: `{r['note'].split(': ', 1)[-1]}`\n")
        f.write(f"\nCVRP on the same 40 customers (unrounded Euclidean, capacity 550, {k} routes at least): "
                f"lower bound {lower:.4f}, best two-arc solution {best:.4f}, so the optimum lies between. The corpus has no "
                "best known solution for this subset (vrp-bks.csv: Golden_1 with 240 customers, 5623.47, not comparable). "
                "redplan minimises energy (power x horizon), not distance; the vehicle distance of a verified plan "
                "is the number to set beside the CVRP optimum. The two hand-built plans show why the comparison is not "
                "meaningful for redplan's cost: the reconfiguration before the first leg, rho = 700 s x (1 + load), sets the "
                "horizon, so ten lightly loaded vehicles (more distance) give a far better plan than the CVRP-optimal two.\n")
    print(open(out + ".md").read())


if __name__ == "__main__":
    main()
