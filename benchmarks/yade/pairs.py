# YADE's side of the pair comparison (benchmarks/yade_vs_demsph.sh, docs/benchmarks.md "YADE"): the grain pairs
# demsph wrote (demsph_bench_yade_pairs --export-pairs) as YADE Polyhedra, one scene, every pair apart from
# the others; YADE's intersection volume (Ig2_Polyhedra_Polyhedra_PolyhedraGeom) and volume-law force
# (Law2_PolyhedraGeom_PolyhedraPhys_Volumetric) against demsph's exact overlap and linear_volume force, and
# the time YADE's interaction loop takes per overlapping pair.
#
#   yade -nx -j1 benchmarks/yade/pairs.py PAIRS_JSON OUT_JSON [SCALE] [STEPS]
#
# SCALE (default 1): YADE sees every length multiplied by SCALE (its geometry has absolute tolerances in
# metres, see docs/benchmarks.md); volumes are compared as V_yade / SCALE^3 and the stiffness is divided by
# SCALE^3, so that the force [N] is the same law. STEPS (default 200): steps of the timed loop.
#
# The stiffness mapping. demsph's linear_volume: Fn = kV Vo (1 + c ḋ), kV = E*/R* [N/m^3], E* the contact
# modulus, R* from the two bounding radii. YADE's Volumetric law: Fn = kn Vo^volumePower, volumePower = 1,
# kn = Y1 Y2 / (Y1 + Y2) from the PolyhedraMat "young" Y of each body (a stiffness per volume, not a Young's
# modulus), no normal damping. Both bodies of pair i get their own material with Y = 2 kV_i / SCALE^3, so
# kn = kV_i / SCALE^3 and YADE's force on the same overlap is demsph's (c = 0 in the pairs file).
#
# A bad or missing file is reported on stderr with the exit code 2; the script installs nothing.
import json
import math
import sys
import time

from yade import polyhedra_utils

VOLUME_TOL = 1e-6   # relative; both codes compute the exact polyhedral overlap in double (rounding ~1e-12)
FORCE_TOL = 1e-6    # relative; the force is kn Vo in both, so it inherits the volume's tolerance
NORMAL_TOL_DEG = 1.0  # the normals are defined differently (listed, not an error): see docs/benchmarks.md


def fail(message):
    sys.stderr.write("pairs.py: " + message + "\n")
    sys.exit(2)


def collect(pairs, ids, scale):
    """YADE's volume, force, normal and centroid of every pair against demsph's, and the disagreements."""
    results, disagreements = [], []
    for p, (ia, ib) in zip(pairs, ids):
        r = {"index": p["index"]}
        va, vb = O.bodies[ia].shape.GetVolume() / scale ** 3, O.bodies[ib].shape.GetVolume() / scale ** 3
        r["body_volume_rel_error"] = max(abs(va - p["volume_a"]) / p["volume_a"], abs(vb - p["volume_b"]) / p["volume_b"])
        i = O.interactions[ia, ib] if O.interactions.has(ia, ib) else None
        if i is None or not i.isReal:
            r.update(yade_volume=0.0, yade_force=0.0, reason="YADE made no interaction")
        else:
            g, ph = i.geom, i.phys
            r["yade_volume"] = g.penetrationVolume / scale ** 3 if g.equivalentPenetrationDepth > 0 else 0.0
            r["yade_force"] = ph.normalForce.norm()
            n = g.normal
            dn = Vector3(*p["normal"])
            r["normal_angle_deg"] = math.degrees(math.acos(max(-1.0, min(1.0, n.dot(dn) / n.norm()))))
            c = g.contactPoint / scale
            r["centroid_offset_over_R"] = (c - Vector3(*p["overlap_centroid"])).norm() / max(p["bounding_radius_a"], p["bounding_radius_b"])
            if g.equivalentPenetrationDepth <= 0:
                r["reason"] = "YADE found the overlap but set its depth to 0 (no force)"
        r["demsph_volume"] = p["overlap_volume"]
        r["demsph_force"] = p["normal_force"]
        r["volume_rel_error"] = abs(r["yade_volume"] - p["overlap_volume"]) / p["overlap_volume"]
        r["force_rel_error"] = abs(r["yade_force"] - p["normal_force"]) / p["normal_force"]
        if r["volume_rel_error"] > VOLUME_TOL or r["force_rel_error"] > FORCE_TOL:
            disagreements.append(r)
        results.append(r)
    return results, disagreements


def main(argv):
    if len(argv) < 3:
        fail("usage: yade -nx -j1 pairs.py PAIRS_JSON OUT_JSON [SCALE] [STEPS]")
    try:
        with open(argv[1]) as f:
            data = json.load(f)
        pairs = data["pairs"]
    except (OSError, ValueError, KeyError) as e:
        fail("%s: cannot read the pairs (%s)" % (argv[1], e))
    scale = float(argv[3]) if len(argv) > 3 else 1.0
    steps = int(argv[4]) if len(argv) > 4 else 200
    nu = data["material"]["nu"]

    O.reset()
    ids = []
    for p in pairs:
        young = 2.0 * p["kV"] / scale ** 3
        mat = O.materials.append(PolyhedraMat(young=young, poisson=nu, frictionAngle=0.0, density=1000.0))
        bodies = []
        for key in ("a", "b"):
            v = [Vector3(*x) * scale for x in p[key]]
            bodies.append(O.bodies.append(polyhedra_utils.polyhedra(O.materials[mat], v=v, fixed=True)))
        ids.append(bodies)
    loop = InteractionLoop([Ig2_Polyhedra_Polyhedra_PolyhedraGeom()], [Ip2_PolyhedraMat_PolyhedraMat_PolyhedraPhys()],
                           [Law2_PolyhedraGeom_PolyhedraPhys_Volumetric()])
    O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Polyhedra_Aabb()]), loop]
    O.dt = 1e-12
    O.run(1, True)

    results, disagreements = collect(pairs, ids, scale)  # cold: new interactions, YADE searches an inside point
    real = sum(1 for i in O.interactions if i.isReal)

    # Timing: the interaction loop alone (no collider, nothing moves), STEPS steps over every pair, the time
    # inside the engine (execTime, ns) so that YADE's Python is not counted.
    O.engines = [ForceResetter(), loop]
    O.timingEnabled = True
    loop.execTime = 0
    cpu0, wall0 = time.process_time(), time.perf_counter()
    O.run(steps, True)
    cpu, wall = time.process_time() - cpu0, time.perf_counter() - wall0
    loop_ns = loop.execTime
    warm, warm_disagreements = collect(pairs, ids, scale)  # warm: YADE starts from the last contact point
    n = len(pairs)
    angles = sorted(r.get("normal_angle_deg", 180.0) for r in results)
    out = {
        "yade_version": version,
        "scale": scale,
        "pairs": n,
        "real_interactions": real,
        "steps": steps,
        "interaction_loop_seconds": loop_ns * 1e-9,
        "run_wall_seconds": wall,
        "run_cpu_seconds": cpu,
        "us_per_pair_loop": loop_ns * 1e-3 / (steps * n),
        "us_per_pair_cpu": cpu * 1e6 / (steps * n),
        "volume_tolerance": VOLUME_TOL,
        "force_tolerance": FORCE_TOL,
        "max_volume_rel_error": max(r["volume_rel_error"] for r in results),
        "max_force_rel_error": max(r["force_rel_error"] for r in results),
        "median_volume_rel_error": sorted(r["volume_rel_error"] for r in results)[n // 2],
        "max_body_volume_rel_error": max(r["body_volume_rel_error"] for r in results),
        "normal_angle_deg_median": angles[n // 2],
        "normal_angle_deg_max": angles[-1],
        "normals_beyond_deg": NORMAL_TOL_DEG,
        "normals_beyond": sum(1 for a in angles if a > NORMAL_TOL_DEG),
        "disagreements": disagreements,
        "warm_max_volume_rel_error": max(r["volume_rel_error"] for r in warm),
        "warm_median_volume_rel_error": sorted(r["volume_rel_error"] for r in warm)[n // 2],
        "warm_disagreements": warm_disagreements,
        "results": results,
    }
    with open(argv[2], "w") as f:
        json.dump(out, f, indent=1)
    print("pairs.py: scale %g: %d pairs, %d real interactions, %d (warm: %d) disagree beyond %g (volume) / %g "
          "(force); %.2f us per pair (loop), %.2f us (cpu)" % (scale, n, real, len(disagreements),
                                                              len(warm_disagreements), VOLUME_TOL, FORCE_TOL,
                                                              out["us_per_pair_loop"], out["us_per_pair_cpu"]))


main(sys.argv)
sys.exit(0)
