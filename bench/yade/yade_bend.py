# Three-point bending of the bonded specimen in YADE, timed, for the stalkdem / YADE speed
# comparison. Runs the scene.json that bench/yade/make_scene.py writes (the same file the
# stalkdem benchmark runs):
#
#   yade -j1 -n -x bench/yade/yade_bend.py scene.json [--rest-steps 1000] [--trace K]
#
# Threads are YADE's own option (-j N, before -x). The script builds the scene, checks that the
# bonded specimen stays at rest for --rest-steps steps with the indenter held still (this also
# warms up the collider), then sets the indenter moving and times O.run(n_steps) alone. The last
# line printed is
#   YADE_RESULT {"threads":..,"particles":..,"bonds":..,"steps":..,"seconds":..,
#                "particle_steps_per_s":..,"bond_updates_per_s":..,"yade_version":"..",...}
#
# Mapping of the scene onto YADE 2023.02a (see bench/yade/README.md):
#   spheres  CohFrictMat, mass and inertia (2/5 m r^2) from the scene, rotations free;
#   boxes    Box bodies, all DOFs blocked; the indenter keeps its prescribed velocity;
#   bonds    one CohFrictPhys per listed pair (utils.createInteraction), with
#              kn = Sn A, ks = St A, kr = Sn I, ktw = St J (A = pi R^2, I = pi R^4/4, J = 2 I),
#              normalAdhesion = sigma_c A, shearAdhesion = tau_c A, elastic moments,
#              and unp = the pair's penetration depth at creation, so that the bond's rest length
#              is its initial distance (YADE's normal force is kn (penetrationDepth - unp));
#   contacts new sphere-sphere and sphere-box contacts are YADE's linear frictional contact
#            (YADE has no Hertz law for CohFrictPhys): kn = E r (E = 2G(1+nu)),
#            ks/kn = 2(1-nu)/(2-nu), friction 0.7 stalk-stalk, 0.5 stalk-steel.
import argparse
import json
import math
import sys
import time

from yade import config

STALK_FRICTION = 0.7  # materials/interactions.yaml, stalk-stalk static friction
STEEL_FRICTION = 0.5  # stalk-steel; YADE takes the smaller angle of the two materials
STEEL_YOUNG, STEEL_POISSON, STEEL_DENSITY = 2.05e11, 0.3, 7850.0


def parse():
    ap = argparse.ArgumentParser(prog="yade -n -x yade_bend.py")
    ap.add_argument("scene", help="scene.json from make_scene.py")
    ap.add_argument("--steps", type=int, help="override the scene's n_steps")
    ap.add_argument("--rest-steps", type=int, default=1000,
                    help="steps of the at-rest check before the timed run (0: none)")
    ap.add_argument("--trace", type=int, default=0,
                    help="run in chunks of K steps and print the indenter force after each "
                         "(0: one O.run, the timed figure)")
    ap.add_argument("--contact-reference", action="store_true",
                    help="leave unp = 0 (YADE's default: the bond's rest state is the touching "
                         "distance), to show the effect on the at-rest check")
    ap.add_argument("--update-rotations", action="store_true",
                    help="keep Ig2_Sphere_Sphere_ScGeom6D.updateRotations (only the total "
                         "moment formulation needs it; the incremental one used here does not)")
    return ap.parse_args(sys.argv[1:])


def build(scene, args):
    O.reset()
    O.dt = scene["time_step"]
    G, nu, rho = scene["shear_modulus"], scene["poisson_ratio"], scene["density"]
    stalk = O.materials.append(CohFrictMat(
        young=2.0 * G * (1.0 + nu), poisson=2.0 * (1.0 - nu) / (2.0 - nu), density=rho,
        frictionAngle=math.atan(STALK_FRICTION), isCohesive=True, momentRotationLaw=False,
        fragile=True, label="stalk"))
    steel = O.materials.append(CohFrictMat(
        young=STEEL_YOUNG, poisson=2.0 * (1.0 - STEEL_POISSON) / (2.0 - STEEL_POISSON),
        density=STEEL_DENSITY, frictionAngle=math.atan(STEEL_FRICTION), isCohesive=False,
        momentRotationLaw=False, label="steel"))

    spheres = []
    for x, y, z, r, m in scene["particles"]:
        b = utils.sphere((x, y, z), r, material=stalk)
        b.state.mass = m
        i = 0.4 * m * r * r
        b.state.inertia = (i, i, i)
        spheres.append(b)
    sphere_ids = O.bodies.append(spheres)

    box_ids = {}
    for bx in scene["boxes"]:
        b = utils.box(tuple(bx["center"]), tuple(bx["half_extents"]), fixed=True, material=steel)
        box_ids[bx["name"]] = O.bodies.append(b)

    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()]),
        InteractionLoop(
            # avoidGranularRatcheting=False: shear velocity at the contact point with the arms
            # x_c - x_i, as our kernel takes it (YADE's default scales the translational part by
            # (r1+r2)/(r1+r2-penetrationDepth), which for a bond with a gap is not 1).
            [Ig2_Sphere_Sphere_ScGeom6D(updateRotations=args.update_rotations,
                                        avoidGranularRatcheting=False),
             Ig2_Box_Sphere_ScGeom6D()],
            [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionNow=False,
                                                      setCohesionOnNewContacts=False)],
            [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(useIncrementalForm=True,
                                                       always_use_moment_law=False)]),
        NewtonIntegrator(damping=0.0, gravity=(0, 0, 0)),
    ]

    # The bonds: exactly the listed pairs, whatever their distance (createInteraction forces the
    # geometry functor), with the parallel bond's springs and strengths.
    for i, j, R, Sn, St, sc, tc in scene["bonds"]:
        I = utils.createInteraction(sphere_ids[i], sphere_ids[j])
        A = math.pi * R * R
        Ib = math.pi * R ** 4 / 4.0
        p = I.phys
        p.kn, p.ks = Sn * A, St * A
        p.kr, p.ktw = Sn * Ib, St * 2.0 * Ib
        p.normalAdhesion, p.shearAdhesion = sc * A, tc * A
        p.cohesionBroken = False
        p.fragile = True
        p.cohesionDisablesFriction = True  # bond shear strength is tau_c A, not + mu Fn
        p.momentRotationLaw = True
        p.maxRollPl = p.maxTwistPl = -1.0  # elastic moments
        p.unp = 0.0 if args.contact_reference else I.geom.penetrationDepth
    return sphere_ids, box_ids


def sphere_speeds(ids):
    v = max(O.bodies[k].state.vel.norm() for k in ids)
    w = max(O.bodies[k].state.angVel.norm() for k in ids)
    return v, w


def intact_bonds():
    return sum(1 for I in O.interactions
               if I.isReal and isinstance(I.phys, CohFrictPhys) and not I.phys.cohesionBroken)


def main():
    args = parse()
    with open(args.scene) as f:
        scene = json.load(f)
    n_steps = args.steps if args.steps is not None else int(scene["n_steps"])
    t0 = time.perf_counter()
    sphere_ids, box_ids = build(scene, args)
    n_p, n_b = len(sphere_ids), len(scene["bonds"])
    indenter = O.bodies[box_ids["indenter"]]
    moving = {box_ids[b["name"]]: b["velocity"] for b in scene["boxes"]}
    # Reference lengths as built: bond-length check (worst |pen - unp| is 0 when unp is set).
    worst_ref = max(abs(I.geom.penetrationDepth - I.phys.unp) for I in O.interactions if I.isReal)
    pen = [I.geom.penetrationDepth for I in O.interactions if I.isReal]
    print(f"yade_bend: {n_p} spheres, {n_b} bonds, {len(box_ids)} boxes; dt {O.dt:g} s; "
          f"threads {O.numThreads}; setup {time.perf_counter() - t0:.2f} s")
    print(f"  bond gaps (-penetrationDepth) {-max(pen) * 1e3:.4f} .. {-min(pen) * 1e3:.4f} mm; "
          f"max |penetrationDepth - unp| {worst_ref:.3e} m")

    rest = {}
    if args.rest_steps > 0:
        for k in moving:
            O.bodies[k].state.vel = (0, 0, 0)
        x0 = [O.bodies[k].state.pos for k in sphere_ids]
        t0 = time.perf_counter()
        O.run(args.rest_steps, True)
        t_rest = time.perf_counter() - t0
        v, w = sphere_speeds(sphere_ids)
        dx = max((O.bodies[k].state.pos - x0[n]).norm() for n, k in enumerate(sphere_ids))
        rest = {"rest_steps": args.rest_steps, "rest_max_velocity": v,
                "rest_max_angular_velocity": w, "rest_max_displacement": dx}
        print(f"  at rest, {args.rest_steps} steps with nothing moving ({t_rest:.2f} s): "
              f"max |v| {v:.3e} m/s, max |w| {w:.3e} rad/s, max displacement {dx:.3e} m, "
              f"intact bonds {intact_bonds()}")

    for k, vel in moving.items():
        O.bodies[k].state.vel = tuple(vel)
    y0 = indenter.state.pos[1]
    chunks = [n_steps] if args.trace <= 0 else \
        [args.trace] * (n_steps // args.trace) + ([n_steps % args.trace] if n_steps % args.trace else [])
    seconds = 0.0
    for c in chunks:
        t0 = time.perf_counter()
        O.run(c, True)
        seconds += time.perf_counter() - t0
        if args.trace > 0:
            print(f"  step {O.iter:7d}: indenter travel {(y0 - indenter.state.pos[1]) * 1e3:.4f} mm, "
                  f"force y {O.forces.f(indenter.id)[1]:.5g} N, intact bonds {intact_bonds()}")

    v, w = sphere_speeds(sphere_ids)
    result = {
        "threads": O.numThreads, "particles": n_p, "bonds": n_b, "steps": n_steps,
        "seconds": seconds, "particle_steps_per_s": n_p * n_steps / seconds,
        "bond_updates_per_s": n_b * n_steps / seconds, "yade_version": config.version,
        "dt": O.dt, "indenter_travel": y0 - indenter.state.pos[1],
        "indenter_force_y": O.forces.f(indenter.id)[1], "intact_bonds_end": intact_bonds(),
        "interactions_end": sum(1 for I in O.interactions if I.isReal),
        "max_velocity_end": v, "unp_reset": not args.contact_reference, **rest,
    }
    print(f"  timed run: {n_steps} steps in {seconds:.3f} s: "
          f"{result['particle_steps_per_s']:.4g} particle-steps/s, "
          f"{result['bond_updates_per_s']:.4g} bond updates/s")
    print("YADE_RESULT " + json.dumps(result, separators=(",", ":")))


main()
