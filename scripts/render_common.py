"""Shared pieces of the documentation renderers (scripts/render_specimen.py and
scripts/render_frames.py): reading stalkdem's VTK files, spheres, tubes, legends, text,
camera placement and fitting, the axis triad and the PNG writer.

Importing this module checks that VTK's Python bindings (Debian: python3-vtk9) can be
imported. When they cannot (a pyenv or venv `python3` first on PATH usually cannot see
Debian's package), the running script is started again once with /usr/bin/python3, which
can; when that does not help either, it exits with a message naming the package.
"""

import argparse
import math
import os
import sys

PROG = os.path.basename(sys.argv[0]) if sys.argv and sys.argv[0] else "render"
_SYSTEM_PYTHON = "/usr/bin/python3"
_REEXEC = "STALK_RENDER_REEXEC"

try:
    from vtkmodules.vtkCommonCore import vtkLookupTable, vtkUnsignedCharArray, vtkVariant
    from vtkmodules.vtkCommonDataModel import vtkBox
    from vtkmodules.vtkCommonTransforms import vtkTransform
    from vtkmodules.vtkFiltersCore import vtkTubeFilter
    from vtkmodules.vtkFiltersExtraction import vtkExtractPolyDataGeometry
    from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
    from vtkmodules.vtkFiltersSources import vtkPlaneSource, vtkRegularPolygonSource, vtkSphereSource
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from vtkmodules.vtkRenderingAnnotation import vtkAxesActor, vtkLegendBoxActor
    from vtkmodules.vtkRenderingCore import (
        vtkActor,
        vtkGlyph3DMapper,
        vtkLightKit,
        vtkPolyDataMapper,
        vtkRenderer,
        vtkRenderWindow,
        vtkTextActor,
        vtkWindowToImageFilter,
    )
    import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text rendering)
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the rendering backend)
except ImportError as error:
    # A pyenv/venv `python3` first on PATH usually cannot see Debian's python3-vtk9:
    # start the script again once with the system interpreter, which can.
    script = os.path.abspath(sys.argv[0]) if sys.argv and sys.argv[0] else ""
    if (script and os.path.exists(_SYSTEM_PYTHON)
            and os.path.realpath(sys.executable) != os.path.realpath(_SYSTEM_PYTHON)
            and not os.environ.get(_REEXEC)):
        os.environ[_REEXEC] = "1"
        os.execv(_SYSTEM_PYTHON, [_SYSTEM_PYTHON, script] + sys.argv[1:])
    sys.exit(f"{PROG}: VTK's Python bindings are missing ({error}); "
             "install python3-vtk9 (apt-get install python3-vtk9)")

# Discrete, colour-blind-safe palette (Okabe-Ito), indexed by the `layer` array.
# Names come from the layer_names field data; these are only the colours.
LAYER_COLOURS = {
    "bast": (0.000, 0.620, 0.451),  # bluish green: the fibrous outer ring
    "core": (0.902, 0.624, 0.000),  # orange: the inner (pith-side) ring
    "node": (0.000, 0.447, 0.698),  # blue: the node's rings
}
SPARE_COLOURS = [(0.835, 0.369, 0.000), (0.800, 0.475, 0.655), (0.337, 0.706, 0.914),
                 (0.941, 0.894, 0.259), (0.5, 0.5, 0.5)]
BOND_COLOUR = (0.22, 0.22, 0.22)
TEXT_COLOUR = (0.10, 0.10, 0.10)
SUBTITLE_COLOUR = (0.3, 0.3, 0.3)
MARGIN = 24  # pixels between the picture's edge and the text, legend and triad
MM = 1000.0  # the files are in metres; everything is drawn in millimetres


def read_polydata(path, hint, empty_ok=False):
    """The poly data of the VTK XML file `path`; exits (saying `hint`) when it is missing,
    or holds no points and not `empty_ok`."""
    if not os.path.isfile(path):
        sys.exit(f"{PROG}: {path} not found ({hint})")
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    if data is None or (data.GetNumberOfPoints() == 0 and not empty_ok):
        sys.exit(f"{PROG}: {path} holds no points")
    return data


def to_millimetres(data):
    transform = vtkTransform()
    transform.Scale(MM, MM, MM)
    scaled = vtkTransformPolyDataFilter()
    scaled.SetTransform(transform)
    scaled.SetInputData(data)
    scaled.Update()
    return scaled.GetOutput()


def string_field(data, name):
    array = data.GetFieldData().GetAbstractArray(name)
    if array is None:
        return []
    return [str(array.GetValue(i)) for i in range(array.GetNumberOfValues())]


def add_picture_options(parser, size, particle_scale, azimuth, elevation, distance, ambient_occlusion):
    """The options of the picture both renderers take (the arguments are their help texts);
    --size, --particle-scale, --azimuth, --elevation and --distance default to None."""
    parser.add_argument("--particle-scale", type=float, default=None, help=particle_scale)
    parser.add_argument("--size", nargs=2, type=int, metavar=("W", "H"), default=None, help=size)
    parser.add_argument("--azimuth", type=float, default=None, help=azimuth)
    parser.add_argument("--elevation", type=float, default=None, help=elevation)
    parser.add_argument("--distance", type=float, default=None, help=distance)
    parser.add_argument("--ambient-occlusion", action=argparse.BooleanOptionalAction, default=True,
                        help=ambient_occlusion)
    parser.add_argument("--colour-bits", type=int, choices=range(4, 9), default=6, metavar="4..8",
                        help="bits per colour channel in the PNG (default 6, which keeps the file "
                             "small; 8 is lossless)")


def layer_names_of(particles):
    """The names of the `layer` indices (field data layer_names), one for every index in use."""
    names = string_field(particles, "layer_names")
    count = int(particles.GetPointData().GetArray("layer").GetRange()[1]) + 1
    while len(names) < count:
        names.append(f"layer {len(names)}")
    return names


def extract(data, bounds):
    """Cells lying wholly inside the box `bounds` (vertices: the particle; lines: both ends)."""
    box = vtkBox()
    box.SetBounds(*bounds)
    extractor = vtkExtractPolyDataGeometry()
    extractor.SetInputData(data)
    extractor.SetImplicitFunction(box)
    extractor.ExtractInsideOn()
    extractor.ExtractBoundaryCellsOff()
    extractor.PassPointsOff()
    extractor.Update()
    return extractor.GetOutput()


def keep_bounds(data, cut, z_range=None):
    """The box of what is drawn: everything, only x >= 0 (centres on the cut plane stay) with
    `cut`, and only z_range = (zmin, zmax) in mm when given."""
    full = data.GetBounds()
    big = 10.0 * max(full[1] - full[0], full[3] - full[2], full[5] - full[4], 1.0)
    eps = 1e-6
    z_min, z_max = (z_range[0] - eps, z_range[1] + eps) if z_range else (-big, big)
    return (-eps if cut else -big, big, -big, big, z_min, z_max)


def layer_lookup_table(names, spare_colours=SPARE_COLOURS):
    """An indexed table: the colour of every layer name, those not in LAYER_COLOURS taking
    the spare colours in turn."""
    table = vtkLookupTable()
    table.SetNumberOfTableValues(len(names))
    table.IndexedLookupOn()
    spare = iter(spare_colours)
    colours = []
    for index, name in enumerate(names):
        colour = LAYER_COLOURS.get(name) or next(spare, (0.5, 0.5, 0.5))
        colours.append(colour)
        table.SetTableValue(index, *colour, 1.0)
        table.SetAnnotation(vtkVariant(index), name)
    table.Build()
    return table, colours


def shade(prop, ambient=0.12, specular=0.25):
    prop.SetInterpolationToPhong()
    prop.SetAmbient(ambient)
    prop.SetDiffuse(0.85)
    prop.SetSpecular(specular)
    prop.SetSpecularPower(35)


def sphere_actor(points, scale, scale_array="radius", resolution=(28, 20)):
    """A sphere at every point of `points`, of radius `scale` x the point's `scale_array`
    value (or of radius `scale` everywhere when scale_array is None)."""
    sphere = vtkSphereSource()
    sphere.SetRadius(1.0)
    sphere.SetThetaResolution(resolution[0])
    sphere.SetPhiResolution(resolution[1])
    mapper = vtkGlyph3DMapper()
    mapper.SetInputData(points)
    mapper.SetSourceConnection(sphere.GetOutputPort())
    if scale_array:
        mapper.SetScaleArray(scale_array)
        mapper.SetScaleModeToScaleByMagnitude()
    else:
        mapper.SetScaleModeToNoDataScaling()
    mapper.SetScaleFactor(scale)
    mapper.ScalingOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    return actor, mapper


def particle_actor(particles, scale, table, array, scalar_range):
    """The particles as spheres of `scale` x their radius, coloured by the point array
    `array` through `table` over `scalar_range`."""
    actor, mapper = sphere_actor(particles, scale)
    mapper.SetLookupTable(table)
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray(array)
    mapper.SetScalarRange(*scalar_range)
    mapper.ScalarVisibilityOn()
    shade(actor.GetProperty())
    return actor


def bond_actor(bonds, radius):
    tubes = vtkTubeFilter()
    tubes.SetInputData(bonds)
    tubes.SetRadius(radius)
    tubes.SetNumberOfSides(10)
    tubes.CappingOff()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(tubes.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetColor(*BOND_COLOUR)
    prop.SetAmbient(0.2)
    prop.SetDiffuse(0.7)
    prop.SetSpecular(0.1)
    return actor


def coloured(source, colour):
    """The polydata of `source`, every cell carrying `colour` as RGB scalars."""
    source.Update()
    symbol = source.GetOutput()
    rgb = vtkUnsignedCharArray()
    rgb.SetName("rgb")
    rgb.SetNumberOfComponents(3)
    for _ in range(symbol.GetNumberOfCells()):
        rgb.InsertNextTuple3(*(round(255 * c) for c in colour))
    symbol.GetCellData().SetScalars(rgb)
    return symbol


def disc_symbol(colour):
    """A legend symbol: a filled disc."""
    disc = vtkRegularPolygonSource()
    disc.SetNumberOfSides(48)
    disc.SetRadius(1.0)
    return coloured(disc, colour)


def bar_symbol(colour, half_height=0.14):
    """A legend symbol: a flat bar (half_height 1 makes it a square)."""
    bar = vtkPlaneSource()
    bar.SetOrigin(-1.0, -half_height, 0.0)
    bar.SetPoint1(1.0, -half_height, 0.0)
    bar.SetPoint2(-1.0, half_height, 0.0)
    return coloured(bar, colour)


def legend_actor(entries, box):
    """A legend of `entries`, (symbol polydata, label) pairs, in the box
    box = (x, y, width, height) in normalized viewport coordinates."""
    legend = vtkLegendBoxActor()
    legend.SetNumberOfEntries(len(entries))
    for index, (symbol, label) in enumerate(entries):
        # a negative entry colour keeps the symbol's own colours and the text's colour
        legend.SetEntry(index, symbol, label, (-1.0, -1.0, -1.0))
    legend.ScalarVisibilityOn()
    legend.BorderOn()
    legend.GetProperty().SetColor(0.75, 0.75, 0.75)
    legend.UseBackgroundOn()
    legend.SetBackgroundColor(1.0, 1.0, 1.0)
    legend.SetBackgroundOpacity(0.9)
    legend.SetPadding(8)
    plain_text(legend.GetEntryTextProperty())
    x, y, width, height = box
    coordinate = legend.GetPositionCoordinate()
    coordinate.SetCoordinateSystemToNormalizedViewport()
    coordinate.SetValue(x, y)
    coordinate2 = legend.GetPosition2Coordinate()
    coordinate2.SetCoordinateSystemToNormalizedViewport()
    coordinate2.SetValue(width, height)
    return legend


def legend_size(rows, width, height):
    """The (width, height) of a legend of `rows` entries, normalized to a width x height picture."""
    return 190.0 / width, (38.0 * rows + 14.0) / height


def plain_text(prop, size=None, colour=TEXT_COLOUR):
    """Arial, upright, not bold, no shadow."""
    prop.SetColor(*colour)
    prop.SetFontFamilyToArial()
    if size:
        prop.SetFontSize(size)
    prop.BoldOff()
    prop.ItalicOff()
    prop.ShadowOff()


def text_actor(text, size, x_px, y_px, bold=False, colour=TEXT_COLOUR):
    """Left-aligned text whose top-left corner is at (x_px, y_px)."""
    actor = vtkTextActor()
    actor.SetInput(text)
    prop = actor.GetTextProperty()
    prop.SetFontFamilyToArial()
    prop.SetFontSize(size)
    prop.SetColor(*colour)
    prop.SetBold(bold)
    prop.ShadowOff()
    prop.SetJustificationToLeft()
    prop.SetLineSpacing(1.25)
    prop.SetVerticalJustificationToTop()
    actor.SetDisplayPosition(int(x_px), int(y_px))
    return actor


def add_captions(renderer, title, subtitle, height):
    """The bold title in the top-left corner and the grey (multi-line) subtitle under it."""
    renderer.AddActor2D(text_actor(title, 30, MARGIN, height - MARGIN, bold=True))
    renderer.AddActor2D(text_actor(subtitle, 19, MARGIN, height - MARGIN - 44, colour=SUBTITLE_COLOUR))


def view_axes(camera):
    """The camera's up and right directions."""
    up = camera.GetViewUp()
    direction = camera.GetDirectionOfProjection()
    right = (direction[1] * up[2] - direction[2] * up[1],
             direction[2] * up[0] - direction[0] * up[2],
             direction[0] * up[1] - direction[1] * up[0])
    return up, right


def silhouette_points(particles, scale, camera):
    """Points bounding the drawn spheres on screen: centre +- radius along the view axes."""
    up, right = view_axes(camera)
    radius = particles.GetPointData().GetArray("radius")
    points = []
    for i in range(particles.GetNumberOfPoints()):
        centre = particles.GetPoint(i)
        r = radius.GetValue(i) * scale
        for axis in (up, right):
            for sign in (-1.0, 1.0):
                points.append(tuple(c + sign * r * a for c, a in zip(centre, axis)))
    return points


def fit_camera(renderer, points, target, iterations=6):
    """Pan and zoom the camera so that `points` fill the viewport box
    target = (left, right, bottom, top) in normalized viewport coordinates."""
    camera = renderer.GetActiveCamera()
    left, right, bottom, top = (2.0 * v - 1.0 for v in target)
    for _ in range(iterations):
        renderer.ResetCameraClippingRange()
        xs, ys = [], []
        for point in points:
            renderer.SetWorldPoint(point[0], point[1], point[2], 1.0)
            renderer.WorldToView()
            view = renderer.GetViewPoint()
            xs.append(view[0])
            ys.append(view[1])
        width, height = max(xs) - min(xs), max(ys) - min(ys)
        zoom = min((right - left) / width, (top - bottom) / height)
        # pan: move the centre of what is drawn onto the centre of the target box
        shift_x = (max(xs) + min(xs)) / 2.0 - (left + right) / 2.0 / zoom
        shift_y = (max(ys) + min(ys)) / 2.0 - (bottom + top) / 2.0 / zoom
        focal = camera.GetFocalPoint()
        renderer.SetWorldPoint(focal[0], focal[1], focal[2], 1.0)
        renderer.WorldToView()
        focal_depth = renderer.GetViewPoint()[2]
        renderer.SetViewPoint(shift_x, shift_y, focal_depth)
        renderer.ViewToWorld()
        world = renderer.GetWorldPoint()
        moved = [w / world[3] for w in world[:3]]
        delta = [m - f for m, f in zip(moved, focal)]
        position = camera.GetPosition()
        camera.SetFocalPoint(*[f + d for f, d in zip(focal, delta)])
        camera.SetPosition(*[p + d for p, d in zip(position, delta)])
        camera.Zoom(zoom)
    renderer.ResetCameraClippingRange()


def _aim(renderer, centre, direction, view_angle, distance):
    camera = renderer.GetActiveCamera()
    camera.SetViewAngle(view_angle)
    camera.SetFocalPoint(*centre)
    camera.SetPosition(*[c + distance * d for c, d in zip(centre, direction)])
    camera.SetViewUp(0.0, 1.0, 0.0)
    camera.OrthogonalizeViewUp()


def place_camera(renderer, centre, azimuth, elevation, view_angle, distance):
    """Look at `centre` from the -x side (azimuth 0), swung towards +z by a positive
    azimuth and raised towards +y by a positive elevation (degrees)."""
    a, e = math.radians(azimuth), math.radians(elevation)
    direction = (-math.cos(e) * math.cos(a), math.sin(e), math.cos(e) * math.sin(a))
    _aim(renderer, centre, direction, view_angle, distance)


def place_camera_end_on(renderer, centre, tilt, roll_azimuth, view_angle, distance):
    """Look down the stalk axis from its +z end, tilted `tilt` degrees off the axis."""
    t, a = math.radians(tilt), math.radians(roll_azimuth)
    direction = (math.sin(t) * math.sin(a), math.sin(t) * math.cos(a), math.cos(t))
    _aim(renderer, centre, direction, view_angle, distance)


def axes_renderer(camera, viewport, layer=1):
    """A small x/y/z triad in `viewport`, oriented like `camera`, drawn over the scene."""
    axes = vtkAxesActor()
    axes.SetTotalLength(1.0, 1.0, 1.0)
    axes.SetShaftTypeToCylinder()
    axes.SetCylinderRadius(0.025)
    axes.SetConeRadius(0.35)
    axes.SetNormalizedTipLength(0.22, 0.22, 0.22)
    axes.SetNormalizedLabelPosition(1.28, 1.28, 1.28)
    for shaft, tip, caption in (
            (axes.GetXAxisShaftProperty(), axes.GetXAxisTipProperty(), axes.GetXAxisCaptionActor2D()),
            (axes.GetYAxisShaftProperty(), axes.GetYAxisTipProperty(), axes.GetYAxisCaptionActor2D()),
            (axes.GetZAxisShaftProperty(), axes.GetZAxisTipProperty(), axes.GetZAxisCaptionActor2D())):
        shaft.SetColor(0.35, 0.35, 0.35)
        tip.SetColor(0.35, 0.35, 0.35)
        caption.GetTextActor().SetTextScaleModeToNone()
        plain_text(caption.GetCaptionTextProperty(), 20)
    axes.SetXAxisLabelText("x")
    axes.SetYAxisLabelText("y")
    axes.SetZAxisLabelText("z")
    renderer = vtkRenderer()
    renderer.SetViewport(*viewport)
    renderer.SetLayer(layer)
    renderer.InteractiveOff()
    renderer.AddActor(axes)
    triad = renderer.GetActiveCamera()
    direction = camera.GetDirectionOfProjection()
    triad.SetFocalPoint(0.5, 0.5, 0.5)
    triad.SetPosition(*[0.5 - 10.0 * d for d in direction])
    triad.SetViewUp(*camera.GetViewUp())
    triad.ParallelProjectionOn()
    renderer.ResetCamera()
    triad.SetParallelScale(triad.GetParallelScale() * 0.95)
    renderer.ResetCameraClippingRange()
    return renderer


def scene_renderer():
    """A white renderer lit by a light kit, with FXAA."""
    renderer = vtkRenderer()
    renderer.SetBackground(1.0, 1.0, 1.0)
    renderer.AutomaticLightCreationOff()
    renderer.RemoveAllLights()
    lights = vtkLightKit()
    lights.SetKeyLightIntensity(0.85)
    lights.AddLightsToRenderer(renderer)
    renderer.UseFXAAOn()
    return renderer


def ambient_occlusion(renderer, radius):
    """Screen-space ambient occlusion sized for particles of `radius` (mm)."""
    renderer.UseSSAOOn()
    renderer.SetSSAORadius(2.7 * radius)
    renderer.SetSSAOBias(0.027 * radius)
    renderer.SetSSAOKernelSize(128)
    renderer.SSAOBlurOn()


def offscreen_window(width, height, layers):
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(width, height)
    window.SetNumberOfLayers(layers)
    return window


def posterize(image, bits):
    """Round every colour channel of `image` to 2**bits levels (black and white stay exact).
    Smooth sphere shading hardly changes at 6 bits, but the PNG gets much smaller."""
    if bits >= 8:
        return
    levels = (1 << bits) - 1
    table = bytes(round(round(v * levels / 255.0) * 255.0 / levels) for v in range(256))
    flat = memoryview(image.GetPointData().GetScalars()).cast("B")
    flat[:] = bytes(flat).translate(table)
    image.Modified()


def write_png(window, path, bits):
    """Render `window` and write it to `path` with `bits` bits per colour channel."""
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    image = grab.GetOutput()
    posterize(image, bits)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.SetCompressionLevel(9)
    writer.Write()
