#!/usr/bin/env python3
"""Render a stalkdem specimen from its own VTK output to a PNG (documentation helper).

    xvfb-run -a python3 scripts/render_specimen.py DIR OUT.png [--section]

DIR is a folder written by `stalk build --out DIR`. The script reads DIR/particles.vtp
(one vertex per particle, point arrays radius, layer, ...; field data layer_names) and
DIR/bonds.vtp (the same points, one line per bond) with vtkXMLPolyDataReader and draws

  * every particle as a sphere of its own radius (vtkGlyph3DMapper scaled by `radius`),
    coloured by `layer` with a discrete palette and a legend built from `layer_names`;
  * every bond as a thin dark-grey tube.

Default view (1600x700): the whole stalk, oblique, with the x < 0 half cut away (particles
whose centre has x >= 0 are kept, and the bonds whose two ends are both kept), so the
hollow centre, the two internode rings (bast, core) and the node's three rings show.
The particles touch, so at their full radius they hide almost all of the bonds.

--section (1600x900): a close-up, end-on view down the stalk axis from its +z end of the
cross-sections around the node (by default 15 mm <= z <= 25 mm). The spheres are drawn
at 60 % of the particle radius there (--particle-scale; the image says so) so that the
bonds between them show.

Both carry a title "NAME: N particles, M bonds" counted from the files (NAME from
DIR/specimen.json), a subtitle saying what is drawn, a legend and an x/y/z triad.
The PNG is written with 6 bits per colour channel (--colour-bits) to keep it small.

Only VTK's Python bindings are needed (Debian: python3-vtk9; no numpy); the drawing code
it shares with scripts/render_frames.py is in scripts/render_common.py. When the
`python3` on PATH cannot import VTK (a pyenv or venv one), the script reruns itself
with /usr/bin/python3. It renders off screen but still wants an X display, hence
xvfb-run. This is never part of the build or the tests; scripts/render_specimen.sh
regenerates docs/images/specimen.png and docs/images/specimen-section.png.
"""

import argparse
import json
import os
import sys

# render_common first: importing it checks that VTK's Python bindings can be imported
from render_common import MARGIN, MM, add_captions, add_picture_options, ambient_occlusion
from render_common import axes_renderer, bar_symbol, bond_actor, BOND_COLOUR, disc_symbol, extract
from render_common import fit_camera, keep_bounds, layer_lookup_table, layer_names_of, legend_actor
from render_common import legend_size, offscreen_window, particle_actor, place_camera
from render_common import place_camera_end_on, read_polydata, scene_renderer, silhouette_points
from render_common import string_field, to_millimetres, write_png


def specimen_name(folder):
    try:
        with open(os.path.join(folder, "specimen.json"), encoding="utf-8") as handle:
            return str(json.load(handle)["name"])
    except (OSError, ValueError, KeyError, TypeError):
        return os.path.basename(os.path.normpath(folder))


def z_extent(particles, array_name, names, wanted):
    """The z range (mm) of the particles whose `array_name` value is called `wanted`."""
    array = particles.GetPointData().GetArray(array_name)
    if array is None or wanted not in names:
        return None
    index = names.index(wanted)
    zs = [particles.GetPoint(i)[2] for i in range(particles.GetNumberOfPoints())
          if int(array.GetValue(i)) == index]
    return (min(zs), max(zs)) if zs else None


def distinct(particles, array_name):
    array = particles.GetPointData().GetArray(array_name)
    if array is None:
        return 0
    return len({int(array.GetValue(i)) for i in range(particles.GetNumberOfPoints())})


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder", metavar="DIR", help="a folder written by `stalk build --out DIR`")
    parser.add_argument("output", metavar="OUT.png", help="the PNG to write")
    parser.add_argument("--section", action="store_true",
                        help="end-on close-up of the cross-sections around the node")
    parser.add_argument("--z-range", nargs=2, type=float, metavar=("ZMIN", "ZMAX"), default=(15.0, 25.0),
                        help="--section: the axial range drawn, in mm (default 15 25)")
    parser.add_argument("--cut", action=argparse.BooleanOptionalAction, default=None,
                        help="draw only the x >= 0 half (default: yes for the overview, no for --section)")
    parser.add_argument("--title", default=None,
                        help="the specimen name in the title (default: `name` in DIR/specimen.json)")
    add_picture_options(
        parser,
        size="image size in pixels (default 1600 700; 1600 900 for --section)",
        particle_scale="sphere radius / particle radius (default 1 for the overview, 0.6 for --section)",
        azimuth="camera: overview, degrees from the -x side towards +z (default -30: nearer the "
                "z = 0 end); --section, which way the view is tilted off the axis, 0 towards +y "
                "and 90 towards +x (default -30)",
        elevation="camera: overview, degrees above the xz-plane (default 24); --section, tilt off "
                  "the stalk axis (default 5)",
        distance="camera distance from the centre of what is drawn, mm (sets the perspective; "
                 "default 160, 24 for --section)",
        ambient_occlusion="shade the overview with screen-space ambient occlusion (default: yes)")
    args = parser.parse_args()

    section = args.section
    cut = args.cut if args.cut is not None else not section
    scale = args.particle_scale if args.particle_scale is not None else (0.6 if section else 1.0)
    width, height = args.size or ((1600, 900) if section else (1600, 700))
    if scale <= 0 or width < 200 or height < 200:
        sys.exit("render_specimen.py: --particle-scale must be positive and --size at least 200 200")

    hint = "write it with `stalk build --out DIR`"
    particles_all = to_millimetres(read_polydata(os.path.join(args.folder, "particles.vtp"), hint))
    bonds_all = to_millimetres(read_polydata(os.path.join(args.folder, "bonds.vtp"), hint))
    for array in ("radius", "layer"):
        if particles_all.GetPointData().GetArray(array) is None:
            sys.exit(f"render_specimen.py: particles.vtp has no `{array}` point array")
    n_particles = particles_all.GetNumberOfPoints()
    n_bonds = bonds_all.GetNumberOfCells()
    layer_names = layer_names_of(particles_all)
    name = args.title or specimen_name(args.folder)
    node = z_extent(particles_all, "section", string_field(particles_all, "section_names"), "node")

    # What is drawn: the x >= 0 half (centres on the cut plane stay) unless --no-cut, and
    # for --section only the stations in the z range. Bonds stay when both their ends do.
    keep = keep_bounds(particles_all, cut, args.z_range if section else None)
    particles = extract(particles_all, keep)
    bonds = extract(bonds_all, keep)
    if particles.GetNumberOfPoints() == 0:
        sys.exit("render_specimen.py: nothing left to draw in the chosen range")

    table, colours = layer_lookup_table(layer_names)
    renderer = scene_renderer()
    # the radius arrays stay in metres: the glyph scale takes them to millimetres
    renderer.AddActor(particle_actor(particles, scale * MM, table, "layer", (0, max(len(layer_names) - 1, 1))))
    min_radius = particles.GetPointData().GetArray("radius").GetRange()[0] * MM
    if bonds.GetNumberOfCells() > 0:
        renderer.AddActor(bond_actor(bonds, (0.10 if section else 0.12) * min_radius))
    if not section and args.ambient_occlusion:
        # screen-space ambient occlusion darkens the inside of the cut-open tube, which
        # makes the hollow centre read as hollow (sized from the particle radius, in mm)
        ambient_occlusion(renderer, min_radius)

    window = offscreen_window(width, height, 2)
    window.AddRenderer(renderer)

    pb = particles.GetBounds()
    centre = ((pb[0] + pb[1]) / 2.0, (pb[2] + pb[3]) / 2.0, (pb[4] + pb[5]) / 2.0)
    margin = MARGIN
    if section:
        place_camera_end_on(renderer, centre,
                            args.elevation if args.elevation is not None else 5.0,
                            args.azimuth if args.azimuth is not None else -30.0, 30.0,
                            args.distance or 24.0)
        target = (0.22, 0.78, 0.04, 0.84)  # room for the legend (left) and the triad (right)
    else:
        place_camera(renderer, centre,
                     args.azimuth if args.azimuth is not None else -30.0,
                     args.elevation if args.elevation is not None else 24.0, 30.0,
                     args.distance or 160.0)
        target = (0.015, 0.985, 0.03, 0.80)
    window.Render()
    fit_camera(renderer, silhouette_points(particles, scale * MM, renderer.GetActiveCamera()), target)

    title = f"{name}: {n_particles} particles, {n_bonds} bonds"
    node_text = f"node stations at z = {node[0]:g} to {node[1]:g} mm" if node else ""
    if section:
        shown = (f"End-on view from the +z end of the {distinct(particles, 'station')} cross-sections "
                 f"between z = {args.z_range[0]:g} and {args.z_range[1]:g} mm"
                 + (f" ({node_text})" if node else "")
                 + f": {particles.GetNumberOfPoints()} particles and {bonds.GetNumberOfCells()} bonds.\n"
                 f"Spheres at {scale:.0%} of the particle radius, so that the bonds between "
                 "touching particles show.")
    else:
        what = "Whole stalk, cut open along its axis (the x < 0 half removed)" if cut else "Whole stalk"
        size = "at the particle radius" if scale == 1.0 else f"at {scale:.0%} of the particle radius"
        hidden = " (touching, they hide most bonds)" if scale >= 0.9 else ""
        shown = (what + (f"; {node_text}" if node else "") + ".\n"
                 + f"{particles.GetNumberOfPoints()} particles and {bonds.GetNumberOfCells()} bonds "
                 f"drawn; spheres {size}{hidden}.")
    add_captions(renderer, title, shown, height)

    with_bonds = bonds.GetNumberOfCells() > 0
    rows = len(layer_names) + (1 if with_bonds else 0)
    box_w, box_h = legend_size(rows, width, height)
    if section:
        legend_box = (margin / width, 0.04, box_w, box_h)
        triad_viewport = (0.84, 0.03, 0.97, 0.26)
    else:
        legend_box = (1.0 - margin / width - box_w, 0.04, box_w, box_h)
        triad_viewport = (1.0 - (margin + 190.0 + 160.0) / width, 0.03, 1.0 - (margin + 200.0) / width, 0.32)
    entries = [(disc_symbol(colour), layer) for layer, colour in zip(layer_names, colours)]
    if with_bonds:
        entries.append((bar_symbol(BOND_COLOUR), "bond"))
    renderer.AddActor2D(legend_actor(entries, legend_box))
    window.AddRenderer(axes_renderer(renderer.GetActiveCamera(), triad_viewport))

    write_png(window, args.output, args.colour_bits)
    print(f"wrote {args.output} ({width}x{height}): {title}")


if __name__ == "__main__":
    main()
