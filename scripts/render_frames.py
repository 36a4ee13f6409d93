#!/usr/bin/env python3
"""Render one frame of a stalkdem load-test run to a PNG (documentation helper).

    xvfb-run -a python3 scripts/render_frames.py RUN_DIR OUT.png [--frame N|last]
        [--colour displacement|layer|tensile_index] [--view oblique|side|end] [--cut]

RUN_DIR is a folder written by `stalk shear|bend|compress|tension --out RUN_DIR`
(docs/output-format.md): particles.pvd, bonds.pvd and tools.pvd list the frames
(frames/particles_NNNNN.vtp, ...), breaks.vtp holds every bond broken, summary.json the
run's inputs and results. The chosen frame (--frame: its number NNNNN, or `last`, the
default: the last one particles.pvd lists) is read with vtkXMLPolyDataReader and drawn:

  * every particle as a sphere of its own radius (vtkGlyph3DMapper scaled by `radius`),
    coloured by (--colour)
      displacement   the magnitude of its displacement since the first frame, in mm
                     (the default; scalar bar),
      layer          its layer (the palette of render_specimen.py, less the spare colours
                     near red; legend from layer_names),
      tensile_index  the largest tensile index sigma/sigma_c of its intact bonds in this
                     frame (0 to 1, 1 = at the tensile strength; scalar bar);
  * the tools of the same frame (frames/tools_NNNNN.vtp: the shear insert's wedge and the
    supports, the bend test's cylinders, the compression plates and platens, planes, as
    squares) as
    translucent light-grey surfaces with their edges drawn, so that the specimen under
    them shows; they are clipped to a box a little larger than the specimen;
  * every bond broken by the frame's time (the points of breaks.vtp whose `time` is at most
    the frame's TimeValue) as a small red sphere (0.4 x the particle radius) at the
    midpoint of its two particles in this frame, drawn over the particles as well
    (semi-transparent) so that the broken region shows even inside the specimen;
  * with --bonds, the intact bonds as thin dark tubes (the spheres are then drawn at 60 %
    of the particle radius unless --particle-scale says otherwise).

--cut removes the particles with x < 0 (their bonds too) so that the inside shows; the
broken bonds are all drawn. Views (--view): oblique (the default; from the -x side, above
and towards the z = 0 end), side (from the -x side, level: the stalk axis z runs to the
right and y, the load direction of the shear, bend and radial compression tests, up) and end
(down the stalk axis from its +z end).

The title reads "NAME (TEST): frame K, displacement D mm" (NAME and TEST from summary.json,
D the frame's tool_displacement), the subtitle gives the peak force of the run and where
it was reached, the number of bonds broken and what the colours mean.

Only VTK's Python bindings are needed (Debian: python3-vtk9; no numpy); the shared
drawing code is in scripts/render_common.py. When the `python3` on PATH cannot import
VTK, the script reruns itself with /usr/bin/python3. It renders off screen but still
wants an X display, hence xvfb-run; scripts/render_frames.sh runs it that way.
"""

import argparse
import csv
import json
import math
import os
import re
import sys
import textwrap
import xml.etree.ElementTree as ElementTree

# render_common first: importing it checks that VTK's Python bindings can be imported
from render_common import MARGIN, MM, PROG, SPARE_COLOURS, add_captions, add_picture_options
from render_common import ambient_occlusion, axes_renderer, bond_actor, disc_symbol
from render_common import extract, fit_camera, keep_bounds, layer_lookup_table, layer_names_of
from render_common import legend_actor, legend_size, offscreen_window, particle_actor, place_camera
from render_common import place_camera_end_on, plain_text, read_polydata, scene_renderer, shade
from render_common import silhouette_points, sphere_actor, to_millimetres, write_png
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkLookupTable, vtkPoints, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPlane, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkClipPolyData, vtkFeatureEdges
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import vtkActor, vtkColorTransferFunction, vtkPolyDataMapper

BREAK_COLOUR = (0.86, 0.08, 0.10)
TOOL_COLOUR = (0.78, 0.79, 0.81)
TOOL_EDGE_COLOUR = (0.42, 0.43, 0.46)
TOOL_OPACITY = 0.35
# the spare layer colours but vermilion and reddish purple, too near the broken bonds' red
SPARE_LAYER_COLOURS = [c for c in SPARE_COLOURS if c not in ((0.835, 0.369, 0.000), (0.800, 0.475, 0.655))]
NO_VALUE_COLOUR = (0.62, 0.62, 0.62)  # particles without a value (tensile_index: no intact bond)
# viridis (matplotlib's perceptually uniform map), sampled at nine points; it has no red,
# so the broken bonds stand out on it
VIRIDIS = [(0.267, 0.005, 0.329), (0.283, 0.141, 0.458), (0.254, 0.265, 0.530),
           (0.207, 0.372, 0.553), (0.164, 0.471, 0.558), (0.128, 0.567, 0.551),
           (0.135, 0.659, 0.518), (0.267, 0.749, 0.441), (0.478, 0.821, 0.318),
           (0.741, 0.873, 0.150), (0.993, 0.906, 0.144)]
COLOURINGS = {
    "displacement": ("coloured by the magnitude of the particles' displacement (since the first frame)",
                     "displacement\n(mm)"),
    "layer": ("coloured by layer", None),
    "tensile_index": ("coloured by the largest tensile index (stress / tensile strength) of the "
                      "particle's intact bonds", "tensile index"),
}
VIEWS = {  # camera defaults: azimuth, elevation (end: the direction of the tilt, the tilt)
    "oblique": (-30.0, 24.0),
    "side": (0.0, 0.0),
    "end": (0.0, 0.0),
}


def fail(message):
    sys.exit(f"{PROG}: {message}")


def collection(run, name):
    """The data sets of RUN/name (a ParaView .pvd): (frame number, time, path), in order."""
    path = os.path.join(run, name)
    if not os.path.isfile(path):
        return []
    try:
        root = ElementTree.parse(path).getroot()
    except ElementTree.ParseError as error:
        fail(f"{path}: {error}")
    entries = []
    for data_set in root.iter("DataSet"):
        file = data_set.get("file", "")
        match = re.search(r"_(\d+)\.vtp$", file)
        if not match:
            continue
        entries.append((int(match.group(1)), float(data_set.get("timestep", "nan")),
                        os.path.join(run, file)))
    return entries


def field_value(data, name, default=None):
    array = data.GetFieldData().GetAbstractArray(name)
    if array is None or array.GetNumberOfValues() == 0:
        return default
    try:
        return float(array.GetVariantValue(0).ToDouble())
    except (AttributeError, TypeError, ValueError):
        return default


def load_summary(run):
    try:
        with open(os.path.join(run, "summary.json"), encoding="utf-8") as handle:
            summary = json.load(handle)
        return summary if isinstance(summary, dict) else {}
    except (OSError, ValueError):
        return {}


def peak_of(summary, run):
    """(peak force N, displacement at the peak mm) from summary.json, else from curve.csv."""
    derived = summary.get("derived") or {}
    force, displacement = derived.get("peak_force"), derived.get("peak_displacement")
    if isinstance(force, (int, float)) and isinstance(displacement, (int, float)):
        return force, displacement * MM
    best = None
    try:
        with open(os.path.join(run, "curve.csv"), encoding="utf-8", newline="") as handle:
            for row in csv.DictReader(handle):
                try:
                    f, d = float(row["force"]), float(row["displacement"])
                except (KeyError, TypeError, ValueError):
                    continue
                if best is None or f > best[0]:
                    best = (f, d * MM)
    except OSError:
        pass
    return best


def number(value):
    """Three significant figures, but whole numbers from 1000 on (no exponents)."""
    return f"{value:.0f}" if abs(value) >= 1000.0 else f"{value:.3g}"


def viridis_table(low, high):
    transfer = vtkColorTransferFunction()
    for index, colour in enumerate(VIRIDIS):
        transfer.AddRGBPoint(low + (high - low) * index / (len(VIRIDIS) - 1), *colour)
    table = vtkLookupTable()
    table.SetNumberOfTableValues(256)
    table.SetRange(low, high)
    for index in range(256):
        table.SetTableValue(index, *transfer.GetColor(low + (high - low) * index / 255.0), 1.0)
    table.SetNanColor(*NO_VALUE_COLOUR, 1.0)
    table.SetBelowRangeColor(*VIRIDIS[0], 1.0)
    table.SetAboveRangeColor(*VIRIDIS[-1], 1.0)
    table.UseBelowRangeColorOn()
    table.UseAboveRangeColorOn()
    return table


def add_point_values(particles, name, values):
    array = vtkDoubleArray()
    array.SetName(name)
    array.SetNumberOfValues(len(values))
    for index, value in enumerate(values):
        array.SetValue(index, value)
    particles.GetPointData().AddArray(array)


def displacement_magnitudes(particles):
    displacement = particles.GetPointData().GetArray("displacement")
    if displacement is None:
        fail("the particles frame has no `displacement` point array")
    return [MM * math.sqrt(sum(c * c for c in displacement.GetTuple3(i)))
            for i in range(particles.GetNumberOfPoints())]


def bond_ends(bonds):
    """The two point ids of every bond (line cell), in bond-id order."""
    ends = []
    lines = bonds.GetLines()
    offsets, connectivity = lines.GetOffsetsArray(), lines.GetConnectivityArray()
    for cell in range(lines.GetNumberOfCells()):
        start = int(offsets.GetValue(cell))
        ends.append((int(connectivity.GetValue(start)), int(connectivity.GetValue(start + 1))))
    return ends


def intact_mask(bonds):
    status = bonds.GetCellData().GetArray("status")
    if status is None:
        fail("the bonds frame has no `status` cell array")
    return [int(status.GetValue(i)) == 1 for i in range(bonds.GetNumberOfCells())]


def tensile_indices(particles, bonds, ends, intact):
    """For every particle the largest tensile_index of its intact bonds (NaN: none left)."""
    index = bonds.GetCellData().GetArray("tensile_index")
    if index is None:
        fail("the bonds frame has no `tensile_index` cell array")
    values = [-math.inf] * particles.GetNumberOfPoints()
    for cell, (i, j) in enumerate(ends):
        if intact[cell]:
            value = index.GetValue(cell)
            values[i] = max(values[i], value)
            values[j] = max(values[j], value)
    return [v if v > -math.inf else math.nan for v in values]


def intact_bonds(bonds, ends, intact):
    """The intact bonds only, as line cells between the frame's points (in mm)."""
    lines = vtkCellArray()
    for cell, (i, j) in enumerate(ends):
        if intact[cell]:
            lines.InsertNextCell(2)
            lines.InsertCellPoint(i)
            lines.InsertCellPoint(j)
    data = vtkPolyData()
    data.SetPoints(bonds.GetPoints())
    data.SetLines(lines)
    return data


def broken_by(breaks, time, bonds, ends):
    """The bonds broken by `time` as points (mm): the midpoint of the bond's two particles
    in this frame, or breaks.vtp's own point where the frame's bonds do not say."""
    points = vtkPoints()
    if breaks is None:
        return points
    times = breaks.GetPointData().GetArray("time")
    ids = breaks.GetPointData().GetArray("bond")
    if times is None:
        fail("breaks.vtp has no `time` point array")
    limit = time + 1e-9 * max(abs(time), 1e-6)
    for k in range(breaks.GetNumberOfPoints()):
        if not times.GetValue(k) <= limit:
            continue
        bond = int(ids.GetValue(k)) if ids is not None else -1
        if bonds is not None and 0 <= bond < len(ends):
            a, b = (bonds.GetPoint(e) for e in ends[bond])
            points.InsertNextPoint(*[(p + q) / 2.0 for p, q in zip(a, b)])
        else:
            points.InsertNextPoint(*breaks.GetPoint(k))
    return points


def clip_to_box(data, bounds):
    """`data` cut down to what lies inside the box `bounds`: clipped by the box's six faces in
    turn, planes, so that a large triangle crossing the box (a plate's square) is cut exactly."""
    for axis in range(3):
        for side, sign in ((bounds[2 * axis], 1.0), (bounds[2 * axis + 1], -1.0)):
            origin, normal = [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
            origin[axis], normal[axis] = side, sign
            plane = vtkPlane()
            plane.SetOrigin(*origin)
            plane.SetNormal(*normal)  # what is kept: the side it points to
            clipper = vtkClipPolyData()
            clipper.SetInputData(data)
            clipper.SetClipFunction(plane)
            clipper.Update()
            data = clipper.GetOutput()
    return data


def tool_actors(tools, bounds):
    """The tools as translucent surfaces with their sharp edges drawn, clipped to `bounds`."""
    edges = vtkFeatureEdges()
    edges.SetInputData(tools)
    edges.BoundaryEdgesOn()
    edges.FeatureEdgesOn()
    edges.SetFeatureAngle(30.0)
    edges.NonManifoldEdgesOff()
    edges.ManifoldEdgesOff()
    edges.ColoringOff()
    edges.Update()
    actors = []
    for data, is_edges in ((clip_to_box(tools, bounds), False),
                           (clip_to_box(edges.GetOutput(), bounds), True)):
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(data)
        mapper.ScalarVisibilityOff()
        actor = vtkActor()
        actor.SetMapper(mapper)
        prop = actor.GetProperty()
        if is_edges:
            prop.SetColor(*TOOL_EDGE_COLOUR)
            prop.SetLineWidth(1.5)
            prop.SetOpacity(0.8)
            prop.LightingOff()
        else:
            prop.SetColor(*TOOL_COLOUR)
            prop.SetOpacity(TOOL_OPACITY)
            shade(prop, ambient=0.35, specular=0.3)
        actors.append((actor, data))
    return actors


def tool_symbol():
    """A legend symbol for the tools: a square of the colour they take on white, outlined."""
    corners = vtkPoints()
    for x, y in ((-1.0, -0.6), (1.0, -0.6), (1.0, 0.6), (-1.0, 0.6)):
        corners.InsertNextPoint(x, y, 0.0)
    face, outline = vtkCellArray(), vtkCellArray()
    face.InsertNextCell(4, [0, 1, 2, 3])
    outline.InsertNextCell(5, [0, 1, 2, 3, 0])
    symbol = vtkPolyData()
    symbol.SetPoints(corners)
    symbol.SetPolys(face)
    symbol.SetLines(outline)
    rgb = vtkUnsignedCharArray()
    rgb.SetNumberOfComponents(3)
    seen = tuple(1.0 - TOOL_OPACITY * (1.0 - c) for c in TOOL_COLOUR)  # over white
    for colour in (TOOL_EDGE_COLOUR, seen):  # cell order: lines first, then polygons
        rgb.InsertNextTuple3(*(round(255 * c) for c in colour))
    symbol.GetCellData().SetScalars(rgb)
    return symbol


def break_actor(points, radius, opacity=1.0):
    data = vtkPolyData()
    data.SetPoints(points)
    actor, _ = sphere_actor(data, radius, scale_array=None, resolution=(16, 12))
    prop = actor.GetProperty()
    prop.SetColor(*BREAK_COLOUR)
    prop.SetOpacity(opacity)
    shade(prop, ambient=0.3, specular=0.2)
    return actor


def nice_ticks(low, high, most=6):
    """Round values from `low` to `high` (both included when round), at most `most` of them."""
    span = high - low
    if span <= 0.0:
        return [low]
    raw = span / (most - 1)
    power = 10.0 ** math.floor(math.log10(raw))
    step = next(m * power for m in (1.0, 2.0, 2.5, 5.0, 10.0) if m * power >= raw)
    ticks, value = [], math.ceil(low / step - 1e-9) * step
    while value <= high + 1e-9 * step:
        ticks.append(round(value, 12))
        value += step
    return ticks


def scalar_bar(table, title, box):
    bar = vtkScalarBarActor()
    bar.SetLookupTable(table)
    bar.SetTitle(title)
    low, high = table.GetRange()
    values = nice_ticks(low, high)
    if len(values) > 1 and high - values[-1] > 0.4 * (values[1] - values[0]):
        values.append(high)  # the top of the range too, when it is well above the last tick
    ticks = vtkDoubleArray()
    for value in values:
        ticks.InsertNextValue(value)
    bar.SetUseCustomLabels(True)
    bar.SetCustomLabels(ticks)
    bar.SetLabelFormat("%.3g")
    bar.SetOrientationToVertical()
    bar.SetBarRatio(0.30)
    bar.UnconstrainedFontSizeOn()
    bar.SetTextPositionToSucceedScalarBar()
    bar.SetVerticalTitleSeparation(10)
    bar.SetTextPad(8)
    plain_text(bar.GetTitleTextProperty(), 19)
    plain_text(bar.GetLabelTextProperty(), 17)
    x, y, width, height = box
    bar.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
    bar.GetPositionCoordinate().SetValue(x, y)
    bar.GetPosition2Coordinate().SetCoordinateSystemToNormalizedViewport()
    bar.GetPosition2Coordinate().SetValue(width, height)
    return bar


def frame_entry(entries, wanted):
    """The entry of frame number `wanted` (or the last one for `last`); None if there is none."""
    if not entries:
        return None
    if wanted == "last":
        return entries[-1]
    return next((entry for entry in entries if entry[0] == wanted), None)


def frame_argument(text):
    if text == "last":
        return text
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError("a frame number (NNNNN of frames/particles_NNNNN.vtp) or `last`")
    if value < 0:
        raise argparse.ArgumentTypeError("frame numbers start at 0")
    return value


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run", metavar="RUN_DIR", help="a folder written by `stalk TEST --out RUN_DIR`")
    parser.add_argument("output", metavar="OUT.png", help="the PNG to write")
    parser.add_argument("--frame", type=frame_argument, default="last", metavar="N|last",
                        help="the frame: its number (NNNNN of frames/particles_NNNNN.vtp), or "
                             "`last` (default), the last one particles.pvd lists")
    parser.add_argument("--colour", choices=list(COLOURINGS), default="displacement",
                        help="what colours the particles (default displacement)")
    parser.add_argument("--view", choices=list(VIEWS), default="oblique",
                        help="oblique (default), side (from -x, the load direction vertical) or "
                             "end (down the axis from +z)")
    parser.add_argument("--cut", action="store_true", help="remove the x < 0 half of the particles")
    parser.add_argument("--bonds", action="store_true", help="draw the intact bonds as thin tubes")
    add_picture_options(
        parser,
        size="image size in pixels (default 1600 900)",
        particle_scale="sphere radius / particle radius (default 1; 0.6 with --bonds)",
        azimuth="camera: oblique and side, degrees from the -x side towards +z (default -30 and "
                "0); end, which way the view is tilted off the axis, 0 towards +y and 90 towards "
                "+x (default 0)",
        elevation="camera: oblique and side, degrees above the xz-plane (default 24 and 0); end, "
                  "tilt off the stalk axis (default 0)",
        distance="camera distance from the centre of what is drawn, mm (sets the perspective; "
                 "default twice the largest extent of it, five times for the end view)",
        ambient_occlusion="shade with screen-space ambient occlusion (default: yes)")
    args = parser.parse_args()
    args.scale = args.particle_scale if args.particle_scale is not None else (0.6 if args.bonds else 1.0)
    args.size = args.size or (1600, 900)
    if args.scale <= 0 or args.size[0] < 200 or args.size[1] < 200:
        fail("--particle-scale must be positive and --size at least 200 200")
    return args


class Frame:
    """One frame of a run: its particles, bonds and tools (in mm), time and broken bonds."""

    def __init__(self, run, wanted):
        hint = "write it with `stalk TEST --out RUN_DIR`"
        frames = collection(run, "particles.pvd")
        if not frames:
            fail(f"{os.path.join(run, 'particles.pvd')} is missing or lists no frames ({hint})")
        chosen = frame_entry(frames, wanted)
        if chosen is None:
            fail(f"no frame {wanted} in particles.pvd (it lists frames "
                 f"{', '.join(str(f[0]) for f in frames)})")
        number_k, listed_time, particles_file = chosen
        bonds_entry = frame_entry(collection(run, "bonds.pvd"), number_k)
        tools_entry = frame_entry(collection(run, "tools.pvd"), number_k)

        self.particles = to_millimetres(read_polydata(particles_file, hint))
        for array in ("radius", "layer"):
            if self.particles.GetPointData().GetArray(array) is None:
                fail(f"{particles_file} has no `{array}` point array")
        self.time = field_value(self.particles, "TimeValue", listed_time)
        self.tool_displacement = field_value(self.particles, "tool_displacement")
        self.number = int(field_value(self.particles, "frame", number_k))
        self.bonds = to_millimetres(read_polydata(bonds_entry[2], hint)) if bonds_entry else None
        if self.bonds is not None and self.bonds.GetNumberOfPoints() != self.particles.GetNumberOfPoints():
            self.bonds = None  # not the same particles: better no bonds than wrong ones
        self.ends = bond_ends(self.bonds) if self.bonds is not None else []
        self.intact = intact_mask(self.bonds) if self.bonds is not None else []
        self.tools = None
        if tools_entry:
            self.tools = to_millimetres(read_polydata(tools_entry[2], hint, empty_ok=True))
        breaks_file = os.path.join(run, "breaks.vtp")
        breaks = None
        if os.path.isfile(breaks_file):
            breaks = to_millimetres(read_polydata(breaks_file, hint, empty_ok=True))
        self.broken = broken_by(breaks, self.time, self.bonds, self.ends)


def colour_particles(frame, colour):
    """Adds the value that colours the particles; returns (table, array, scalar range, the
    layer colours or None, whether some particle has no value)."""
    particles = frame.particles
    if colour == "layer":
        table, layer_colours = layer_lookup_table(layer_names_of(particles), SPARE_LAYER_COLOURS)
        return table, "layer", (0, max(len(layer_colours) - 1, 1)), layer_colours, False
    if colour == "displacement":
        values = displacement_magnitudes(particles)
        high = max(values)
        scalar_range = (0.0, high if high > 0.0 else 1.0)
    else:
        if frame.bonds is None:
            fail(f"--colour tensile_index needs the bonds of frame {frame.number} (bonds.pvd)")
        values = tensile_indices(particles, frame.bonds, frame.ends, frame.intact)
        scalar_range = (0.0, 1.0)
    add_point_values(particles, "colour_value", values)
    missing = any(math.isnan(v) for v in values)
    return viridis_table(*scalar_range), "colour_value", scalar_range, None, missing


def overlay_renderer(renderer, layer):
    """A renderer drawn over `renderer` (on `layer`) with the same camera and lights."""
    overlay = scene_renderer()
    overlay.UseFXAAOff()
    overlay.SetLayer(layer)
    overlay.InteractiveOff()
    overlay.SetActiveCamera(renderer.GetActiveCamera())
    return overlay


def subtitle_lines(frame, summary, run, args, drawn, n_tools, width):
    broken = frame.broken.GetNumberOfPoints()
    peak = peak_of(summary, run)
    first = ("Peak " + (f"{number(peak[0])} N at {number(peak[1])} mm" if peak else "force unknown")
             + f"; {broken} bond{'' if broken == 1 else 's'} broken"
             + (" (red; those hidden among the particles show through, paler)" if broken else "")
             + f"; {COLOURINGS[args.colour][0]}.")
    second = (f"t = {number(frame.time * 1000.0)} ms; {drawn[0]} particles drawn"
              + ((" (the x < 0 half removed; the broken bonds all drawn)" if broken
                  else " (the x < 0 half removed)") if args.cut else "")
              + (" as spheres at the particle radius" if args.scale == 1.0
                 else f" as spheres at {args.scale:.0%} of the particle radius")
              + (f", and {drawn[1]} intact bonds" if drawn[1] is not None else "")
              + (f"; {n_tools} tool{'' if n_tools == 1 else 's'}, translucent" if n_tools else "")
              + ".")
    columns = max(40, int((width - 2 * MARGIN) / 9.6))  # about 9.6 pixels a character at 19 px
    return textwrap.wrap(first, columns) + textwrap.wrap(second, columns)


def main():
    args = parse_arguments()
    width, height = args.size
    run = args.run
    frame = Frame(run, args.frame)
    particles_all = frame.particles
    table, array, scalar_range, layer_colours, missing = colour_particles(frame, args.colour)

    # what is drawn: all particles, or with --cut those with x >= 0 (and the bonds whose two
    # ends are drawn); every broken bond
    keep = keep_bounds(particles_all, args.cut)
    particles = extract(particles_all, keep)
    if particles.GetNumberOfPoints() == 0:
        fail("nothing left to draw")
    drawn_bonds = None
    if args.bonds and frame.bonds is not None:
        drawn_bonds = extract(intact_bonds(frame.bonds, frame.ends, frame.intact), keep)

    renderer = scene_renderer()
    # the radius arrays stay in metres: the glyph scale takes them to millimetres
    renderer.AddActor(particle_actor(particles, args.scale * MM, table, array, scalar_range))
    radius = particles_all.GetPointData().GetArray("radius").GetRange()
    min_radius, mean_radius = radius[0] * MM, (radius[0] + radius[1]) / 2.0 * MM
    if drawn_bonds is not None and drawn_bonds.GetNumberOfCells() > 0:
        renderer.AddActor(bond_actor(drawn_bonds, 0.12 * min_radius))

    # the tools, clipped to a box around the specimen: the supports and the part of a tool
    # near the specimen show, and a tall insert or a large plate does not shrink the picture
    pb = particles_all.GetBounds()
    pad = 0.75 * max(pb[1] - pb[0], pb[3] - pb[2]) + 2.0 * mean_radius
    box = (pb[0] - pad, pb[1] + pad, pb[2] - pad, pb[3] + pad, pb[4] - pad, pb[5] + pad)
    tool_points = []
    n_tools = 0
    if frame.tools is not None and frame.tools.GetNumberOfCells() > 0:
        for actor, data in tool_actors(frame.tools, box):
            renderer.AddActor(actor)
            tool_points.extend(data.GetPoint(i) for i in range(data.GetNumberOfPoints()))
        n_tools = len(set(cell_values(frame.tools, "tool"))) or 1
        renderer.SetUseDepthPeeling(1)
        renderer.SetMaximumNumberOfPeels(8)
        renderer.SetOcclusionRatio(0.0)
    n_broken = frame.broken.GetNumberOfPoints()
    if n_broken:
        renderer.AddActor(break_actor(frame.broken, 0.4 * mean_radius))
    if args.ambient_occlusion:
        ambient_occlusion(renderer, min_radius)

    window = offscreen_window(width, height, 3)
    window.AddRenderer(renderer)
    if n_broken:
        # the broken bonds once more, over everything and half transparent, so that those
        # hidden among the particles show as well
        overlay = overlay_renderer(renderer, 1)
        overlay.AddActor(break_actor(frame.broken, 0.4 * mean_radius, opacity=0.55))
        window.AddRenderer(overlay)

    # title and subtitle, top left
    summary = load_summary(run)
    inputs = summary.get("inputs") or {}
    title = str(inputs.get("name") or os.path.basename(os.path.normpath(run)))
    if inputs.get("test"):
        title += f" ({inputs['test']})"
    title += f": frame {frame.number}"
    if frame.tool_displacement is not None:
        title += f", displacement {number(frame.tool_displacement * MM)} mm"
    drawn = (particles.GetNumberOfPoints(), drawn_bonds.GetNumberOfCells() if drawn_bonds else None)
    lines = subtitle_lines(frame, summary, run, args, drawn, n_tools, width)
    add_captions(renderer, title, "\n".join(lines), height)
    text_height = MARGIN + 44 + 24 * len(lines) + 20

    # camera: what is drawn fills the picture but for the text (top) and the column on the
    # right that holds the legend, the axis triad and the scalar bar
    column = 200.0
    fb = particles.GetBounds()
    boxes = [fb]
    if tool_points:
        xs, ys, zs = zip(*tool_points)
        boxes.append((min(xs), max(xs), min(ys), max(ys), min(zs), max(zs)))
    lo = [min(b[2 * k] for b in boxes) for k in range(3)]
    hi = [max(b[2 * k + 1] for b in boxes) for k in range(3)]
    centre = [(a + b) / 2.0 for a, b in zip(lo, hi)]
    # far enough for a mild perspective; down the axis from further, or the near end swamps it
    distance = args.distance or (5.0 if args.view == "end" else 2.0) * max(b - a for a, b in zip(lo, hi))
    azimuth, elevation = VIEWS[args.view]
    azimuth = args.azimuth if args.azimuth is not None else azimuth
    elevation = args.elevation if args.elevation is not None else elevation
    if args.view == "end":
        place_camera_end_on(renderer, centre, elevation, azimuth, 30.0, distance)
    else:
        place_camera(renderer, centre, azimuth, elevation, 30.0, distance)
    window.Render()
    camera = renderer.GetActiveCamera()
    target = (0.015, 1.0 - (MARGIN + column + 16.0) / width, 0.03, 1.0 - text_height / height)
    fit_camera(renderer, silhouette_points(particles, args.scale * MM, camera) + tool_points, target)

    # the right-hand column, bottom up: legend (layers, broken bond, tool), triad, scalar bar
    entries = []
    if layer_colours:
        names = layer_names_of(particles_all)
        entries += [(disc_symbol(colour), name) for name, colour in zip(names, layer_colours)]
    if missing:
        entries.append((disc_symbol(NO_VALUE_COLOUR), "no intact bond"))
    if n_broken:
        entries.append((disc_symbol(BREAK_COLOUR), "broken bond"))
    if n_tools:
        entries.append((tool_symbol(), "tool"))
    left = 1.0 - (MARGIN + column) / width
    bottom = 0.04
    if entries:
        # as wide as the longest label needs: the legend sizes its text to fit the box
        box_w = min(column, 70.0 + 10.0 * max(len(label) for _, label in entries)) / width
        box_h = legend_size(len(entries), width, height)[1]
        renderer.AddActor2D(legend_actor(entries, (1.0 - MARGIN / width - box_w, bottom, box_w, box_h)))
        bottom += box_h + 0.02
    triad_h = 150.0 / height
    window.AddRenderer(axes_renderer(camera, (left + 20.0 / width, bottom,
                                              1.0 - (MARGIN + 20.0) / width, bottom + triad_h), layer=2))
    bottom += triad_h + 0.03
    bar_title = COLOURINGS[args.colour][1]
    if bar_title:
        top = min(1.0 - text_height / height, bottom + 380.0 / height)
        renderer.AddActor2D(scalar_bar(table, bar_title, (left, bottom, column / width, top - bottom)))

    write_png(window, args.output, args.colour_bits)
    print(f"wrote {args.output} ({width}x{height}): {title}")


def cell_values(data, name):
    array = data.GetCellData().GetArray(name)
    if array is None:
        return []
    return [int(array.GetValue(i)) for i in range(array.GetNumberOfTuples())]


if __name__ == "__main__":
    main()
