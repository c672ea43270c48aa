# YADE's side of the bed comparison (benchmarks/yade_vs_demsph.sh, docs/benchmarks.md "YADE"): the bodies of a
# demsph DEM case (demsph_bench_yade_pairs --export-case: world vertices, tile copies expanded) as YADE
# Polyhedra in a periodic cell, under the case's gravity, with demsph's time step, for a given number of steps;
# the wall and CPU time of the run, and what the bed did (contacts, the floor's force, kinetic energy).
#
#   yade -nx -j1 benchmarks/yade/bed.py BODIES_JSON CASE_JSON DT STEPS OUT_JSON
#
# The mapping (the same as pairs.py): demsph's linear_volume kV = E*/R* [N/m^3] depends on the pair (R* from
# the two bounding radii); YADE's kn = Y1 Y2 / (Y1 + Y2) is built from one "young" Y per material. With two
# kinds of body, free grains (g) and fixed floor tiles (f), both pair kinds are exact: Yg = 2 kV_gg and
# Yf = kV_gf Yg / (Yg - kV_gf). More kinds of body than that are refused (no exact mapping).
# What YADE's law lacks: the normal damping c (Fn (1 + c ḋ)), so NewtonIntegrator runs undamped; friction is
# YADE's elastic-plastic shear spring (ks = Y1 ν1 Y2 ν2 / (Y1 ν1 + Y2 ν2), tan φ = μ), not smoothed_coulomb.
import json
import math
import sys
import time

from yade import polyhedra_utils


def fail(message):
    sys.stderr.write("bed.py: " + message + "\n")
    sys.exit(2)


def contact_modulus(a, b):
    return 1.0 / ((1.0 - a["nu"] ** 2) / a["E"] + (1.0 - b["nu"] ** 2) / b["E"])


def main(argv):
    if len(argv) != 6:
        fail("usage: yade -nx -j1 bed.py BODIES_JSON CASE_JSON DT STEPS OUT_JSON")
    try:
        bodies = json.load(open(argv[1]))["bodies"]
        case = json.load(open(argv[2]))
    except (OSError, ValueError, KeyError) as e:
        fail("cannot read %s or %s (%s)" % (argv[1], argv[2], e))
    dt, steps = float(argv[3]), int(argv[4])
    free = [b for b in bodies if b["motion"] == "free"]
    fixed = [b for b in bodies if b["motion"] == "fixed"]
    if len(free) + len(fixed) != len(bodies):
        fail("%s: only free and fixed bodies can be mapped (a prescribed motion is not)" % argv[1])
    kinds = {(b["bounding_radius"], json.dumps(b["material"], sort_keys=True)) for b in free}
    floor_kinds = {(b["bounding_radius"], json.dumps(b["material"], sort_keys=True)) for b in fixed}
    if len(kinds) != 1 or len(floor_kinds) > 1:
        fail("%s: the stiffness mapping needs one kind of free body and at most one kind of fixed body, found "
             "%d and %d" % (argv[1], len(kinds), len(floor_kinds)))
    g, f = free[0], fixed[0] if fixed else None
    kv_gg = contact_modulus(g["material"], g["material"]) / (g["bounding_radius"] / 2.0)
    young_g = 2.0 * kv_gg
    young_f = young_g
    kv_gf = None
    if f:
        rstar = g["bounding_radius"] * f["bounding_radius"] / (g["bounding_radius"] + f["bounding_radius"])
        kv_gf = contact_modulus(g["material"], f["material"]) / rstar
        if not kv_gf < young_g:
            fail("no YADE 'young' gives both kV_gg = %g and kV_gf = %g N/m^3" % (kv_gg, kv_gf))
        young_f = kv_gf * young_g / (young_g - kv_gf)

    lo, hi = case["domain"]["box"]
    O.reset()
    O.periodic = True
    O.cell.hSize = Matrix3(hi[0] - lo[0], 0, 0, 0, hi[1] - lo[1], 0, 0, 0, hi[2] - lo[2])
    shift = Vector3(-lo[0], -lo[1], -lo[2])  # YADE's cell starts at the origin
    mats = {}
    for name, b, young in (("grain", g, young_g), ("floor", f, young_f)):
        if b is None:
            continue
        mats[name] = O.materials.append(PolyhedraMat(young=young, poisson=b["material"]["nu"],
                                                     frictionAngle=math.atan(b["material"]["friction"]),
                                                     density=b["density"]))
    free_ids, floor_ids = [], []
    for b in bodies:
        kind = "grain" if b["motion"] == "free" else "floor"
        v = [Vector3(*x) + shift for x in b["vertices"]]
        # Masks: floor tiles (3) never meet each other (avoidSelfInteractionMask 2 below), as in demsph, which
        # skips pairs of fixed bodies; grains (1) meet grains and tiles.
        body = polyhedra_utils.polyhedra(O.materials[mats[kind]], v=v, fixed=(kind == "floor"),
                                         mask=(1 if kind == "grain" else 3))
        (free_ids if kind == "grain" else floor_ids).append(O.bodies.append(body))
    mass_error = max(abs(O.bodies[i].state.mass - b["mass"]) / b["mass"] for i, b in zip(free_ids, free))
    gravity = Vector3(*case.get("gravity", [0, 0, 0]))
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Polyhedra_Aabb()], avoidSelfInteractionMask=2),
        InteractionLoop([Ig2_Polyhedra_Polyhedra_PolyhedraGeom()], [Ip2_PolyhedraMat_PolyhedraMat_PolyhedraPhys()],
                        [Law2_PolyhedraGeom_PolyhedraPhys_Volumetric()]),
        NewtonIntegrator(damping=0.0, gravity=gravity),
    ]
    O.dt = dt
    contacts_max = [0]
    window = []  # the floor's force [N] sampled over the last 30 % of the steps (demsph's body_force monitor)

    def count():
        n = sum(1 for i in O.interactions if i.isReal and i.geom.equivalentPenetrationDepth > 0)
        contacts_max[0] = max(contacts_max[0], n)
        if O.iter >= 0.7 * steps:
            total = Vector3(0, 0, 0)
            for i in floor_ids:
                total += O.forces.f(i)
            window.append(total)

    # 200 samples: their Python costs well under 1 % of the run.
    O.engines = O.engines + [PyRunner(command="count()", iterPeriod=max(1, steps // 200))]
    globals()["count"] = count
    cpu0, wall0 = time.process_time(), time.perf_counter()
    O.run(steps, True)
    cpu, wall = time.process_time() - cpu0, time.perf_counter() - wall0
    floor_force = Vector3(0, 0, 0)
    for i in floor_ids:
        floor_force += O.forces.f(i)
    ke = sum(0.5 * O.bodies[i].state.mass * O.bodies[i].state.vel.squaredNorm() +
             0.5 * O.bodies[i].state.angVel.dot(O.bodies[i].state.angMom) for i in free_ids)
    out = {
        "yade_version": version,
        "bodies": len(bodies),
        "free_bodies": len(free_ids),
        "steps": steps,
        "dt": dt,
        "sim_time": steps * dt,
        "wall_seconds": wall,
        "cpu_seconds": cpu,
        "free_body_steps_per_s_wall": len(free_ids) * steps / wall,
        "free_body_steps_per_s_cpu": len(free_ids) * steps / cpu,
        "contacts_max": contacts_max[0],
        "floor_force_final": [floor_force[0], floor_force[1], floor_force[2]],
        "floor_force_mean_last_30_percent": [sum(f[k] for f in window) / max(1, len(window)) for k in range(3)],
        "floor_force_samples": len(window),
        "weight": sum(b["mass"] for b in free) * gravity.norm(),
        "kinetic_energy_final": ke,
        "young_grain": young_g,
        "young_floor": young_f,
        "kV_grain_grain": kv_gg,
        "kV_grain_floor": kv_gf,
        "mass_rel_error_max": mass_error,
    }
    with open(argv[5], "w") as fo:
        json.dump(out, fo, indent=1)
    print("bed.py: %d bodies (%d free), %d steps of %g s in %.2f s wall, %.2f s CPU: %.4g free body-steps/s (CPU); "
          "at most %d contacts" % (len(bodies), len(free_ids), steps, dt, wall, cpu, out["free_body_steps_per_s_cpu"],
                                   contacts_max[0]))


main(sys.argv)
sys.exit(0)
