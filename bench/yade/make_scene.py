#!/usr/bin/python3
"""Three-point bending scene of a built specimen, for the stalkdem / YADE speed comparison.

Reads particles.vtp and bonds.vtp of a `stalk build` output folder and writes scene.json, the
one description both engines run (bench/yade/yade_bend.py on the YADE side, the C++ benchmark
on ours):

  {"time_step": s, "n_steps": int,
   "density": kg/m^3, "shear_modulus": Pa, "poisson_ratio": -,      sphere material (Hertz side)
   "particles": [[x, y, z, radius, mass], ...],                       m, kg; physical radius
   "bonds": [[i, j, radius, Sn, St, sigma_c, tau_c], ...],            m, N/m^3, N/m^3, Pa, Pa
   "boxes": [{"name", "center", "half_extents", "velocity"}, ...]}    m, m, m/s

Scene: the specimen axis is z, the cross-section lies in the xy plane. Two fixed support boxes
touch the underside of the tube (−y side) at mid-length ∓ span/2; the indenter box sits `gap`
above the top of the tube (+y side) at mid-length and moves in −y at a constant speed.

Run with the system Python (it needs python3-vtk9 and python3-yaml):
  /usr/bin/python3 bench/yade/make_scene.py /tmp/spec --out /tmp/spec/scene.json
"""
import argparse
import json
import math
import os
import sys

import numpy as np
import vtk
import yaml
from vtk.util.numpy_support import vtk_to_numpy

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def read_vtp(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    if data is None or data.GetNumberOfPoints() == 0:
        sys.exit(f"make_scene: cannot read {path}")
    return data


def string_array(field_data, name):
    a = field_data.GetAbstractArray(name)
    return [a.GetValue(k) for k in range(a.GetNumberOfValues())] if a else []


def quantity(entry):
    """`value: 1.1e8 Pa` or `value: 0.2` -> float (SI units, as the material files write them)."""
    v = entry["value"] if isinstance(entry, dict) else entry
    return float(str(v).split()[0])


def material_constants(names, folder):
    """Density, shear modulus and Poisson ratio shared by the named materials."""
    values = []
    for name in names:
        path = os.path.join(folder, name + ".yaml")
        with open(path) as f:
            m = yaml.safe_load(f)
        values.append((quantity(m["density"]), quantity(m["shear_modulus"]),
                       quantity(m["poisson_ratio"])))
    if any(v != values[0] for v in values[1:]):
        sys.exit("make_scene: the specimen's materials differ " + str(dict(zip(names, values)))
                 + "; the scene carries one sphere material")
    return values[0]


def touch_offset(dx, dz, r):
    """Vertical distance, from a sphere centre to a horizontal box face, at which a sphere of
    radius r touches the face when its centre lies dx, dz outside the face's edges (0 inside);
    None if it cannot touch the face from straight above or below."""
    d2 = dx * dx + dz * dz
    return math.sqrt(r * r - d2) if d2 < r * r else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("build", help="stalk build output folder (particles.vtp, bonds.vtp)")
    ap.add_argument("--out", help="scene file (default: BUILD/scene.json)")
    ap.add_argument("--steps", type=int, default=20000, help="number of steps (20000)")
    ap.add_argument("--dt", type=float, default=1.57e-6, help="time step, s (1.57e-6)")
    ap.add_argument("--speed", type=float, default=0.1, help="indenter speed, m/s (0.1)")
    ap.add_argument("--span", type=float, default=0.060, help="support span, m (0.060)")
    ap.add_argument("--gap", type=float, default=1e-4,
                    help="initial gap between indenter and tube, m (1e-4)")
    ap.add_argument("--materials", default=os.path.join(REPO, "materials"),
                    help="folder of the material files (default: the repository's materials/)")
    a = ap.parse_args()

    parts = read_vtp(os.path.join(a.build, "particles.vtp"))
    bonds = read_vtp(os.path.join(a.build, "bonds.vtp"))
    pd = parts.GetPointData()
    x = vtk_to_numpy(parts.GetPoints().GetData()).astype(float)
    radius = vtk_to_numpy(pd.GetArray("radius")).astype(float)
    mass = vtk_to_numpy(pd.GetArray("mass")).astype(float)
    n = len(x)

    # Bonds: lines i-j with one cell-data row each.
    cd = bonds.GetCellData()
    conn = vtk_to_numpy(bonds.GetLines().GetData()).reshape(-1, 3)
    if not (conn[:, 0] == 2).all():
        sys.exit("make_scene: bonds.vtp holds a cell that is not a two-point line")
    ij = conn[:, 1:].astype(int)
    cols = {k: vtk_to_numpy(cd.GetArray(k)).astype(float) for k in (
        "bond_radius", "normal_stiffness", "shear_stiffness", "critical_normal_stress",
        "critical_shear_stress")}
    status = vtk_to_numpy(cd.GetArray("status"))
    intact = status == 1
    if ij.max() >= n:
        sys.exit("make_scene: a bond names a particle that does not exist")

    # Sphere material (for the Hertz-Mindlin contact of non-bonded pairs on our side).
    names = string_array(pd if pd.HasArray("material_names") else parts.GetFieldData(),
                         "material_names")
    used = sorted(set(vtk_to_numpy(pd.GetArray("material")).tolist()))
    density, shear_modulus, poisson = material_constants([names[k] for k in used], a.materials)
    mass_from_density = density * 4.0 / 3.0 * math.pi * radius ** 3
    if np.abs(mass / mass_from_density - 1).max() > 1e-9:
        sys.exit("make_scene: particle masses do not follow the material density")

    # Geometry of the fixture: mid-length, span, the tube's bottom and top under each box.
    z0, z1 = x[:, 2].min(), x[:, 2].max()
    zmid = 0.5 * (z0 + z1)
    width = np.abs(x[:, 0]).max() + radius.max()  # half width of the tube in x
    half_x = math.ceil((width + 1e-3) / 5e-4) * 5e-4  # covers the tube with 1 mm to spare
    half = [half_x, 2e-3, 2e-3]  # 4 mm thick in y, 4 mm wide along z

    def face_limit(zc, below):
        """y of the box face that just touches the tube: top face of a support below it
        (the lowest point of the tube over the face), or bottom face of the indenter above."""
        best = None
        for (xi, yi, zi), r in zip(x, radius):
            h = touch_offset(max(0.0, abs(xi) - half[0]), max(0.0, abs(zi - zc) - half[2]), r)
            if h is None:
                continue
            y = yi - h if below else yi + h
            best = y if best is None else (min(best, y) if below else max(best, y))
        return best

    boxes = []
    for name, zc in (("support_left", zmid - 0.5 * a.span), ("support_right", zmid + 0.5 * a.span)):
        top = face_limit(zc, below=True)
        boxes.append({"name": name, "center": [0.0, top - half[1], zc],
                      "half_extents": list(half), "velocity": [0.0, 0.0, 0.0]})
    bottom = face_limit(zmid, below=False) + a.gap
    boxes.append({"name": "indenter", "center": [0.0, bottom + half[1], zmid],
                  "half_extents": list(half), "velocity": [0.0, -a.speed, 0.0]})

    scene = {
        "time_step": a.dt,
        "n_steps": a.steps,
        "density": density,
        "shear_modulus": shear_modulus,
        "poisson_ratio": poisson,
        "particles": [[*map(float, x[k]), float(radius[k]), float(mass[k])] for k in range(n)],
        "bonds": [[int(ij[k, 0]), int(ij[k, 1]), float(cols["bond_radius"][k]),
                   float(cols["normal_stiffness"][k]), float(cols["shear_stiffness"][k]),
                   float(cols["critical_normal_stress"][k]), float(cols["critical_shear_stress"][k])]
                  for k in range(len(ij)) if intact[k]],
        "boxes": boxes,
    }
    out = a.out or os.path.join(a.build, "scene.json")
    with open(out, "w") as f:
        json.dump(scene, f, separators=(",", ":"))
        f.write("\n")

    travel = a.speed * a.dt * a.steps
    print(f"scene {out}: {n} particles, {len(scene['bonds'])} bonds, "
          f"z {z0 * 1e3:.2f}..{z1 * 1e3:.2f} mm (mid {zmid * 1e3:.2f} mm), span {a.span * 1e3:.1f} mm")
    for b in boxes:
        c, h = b["center"], b["half_extents"]
        print(f"  {b['name']:13s} centre ({c[0] * 1e3:.3f}, {c[1] * 1e3:.4f}, {c[2] * 1e3:.2f}) mm, "
              f"half extents ({h[0] * 1e3:.2f}, {h[1] * 1e3:.2f}, {h[2] * 1e3:.2f}) mm, "
              f"velocity {b['velocity']} m/s")
    print(f"  dt {a.dt:g} s, {a.steps} steps ({a.dt * a.steps * 1e3:.2f} ms): indenter travels "
          f"{travel * 1e3:.3f} mm, {max(travel - a.gap, 0) * 1e3:.3f} mm past first touch")


if __name__ == "__main__":
    main()
