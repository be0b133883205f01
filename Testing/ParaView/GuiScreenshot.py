"""The first Apply in the real paraview GUI shows the lit scene: starts paraview on
GuiFirstApply.py (Cornell Box, then Shaft Radiosity, shown as Apply shows them), waits
for its marker, lets the event loop paint, photographs the whole X screen with
`xwd -root`, writes it as PNG and checks it: the red and the green wall are there, the
light is white, and the picture has many colours (not the flat grey square of an
outside view or the one blue of a colour map spanning the light).

  GuiScreenshot.py PARAVIEW OUTPUT_DIR
"""
import os
import shutil
import subprocess
import sys
import time

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGWriter

paraview, out = sys.argv[1], sys.argv[2]
here = os.path.dirname(os.path.abspath(__file__))
marker = os.path.join(out, "GuiFirstApply.marker")
xwd_file = os.path.join(out, "gui_first_apply.xwd")
png = os.path.join(out, "gui_first_apply.png")
for f in (marker, xwd_file, png):
    if os.path.exists(f):
        os.remove(f)
if not shutil.which("xwd"):
    sys.exit("FAIL: xwd not found (Debian package x11-apps)")


def read_xwd(path):
    """An XWD file (X11 window dump, ZPixmap, 24 or 32 bits per pixel) as an RGB array."""
    data = open(path, "rb").read()
    header = numpy.frombuffer(data[:100], dtype=">u4")
    header_size, _, pixmap_format, _, width, height = header[:6]
    byte_order, bits_per_pixel, bytes_per_line = header[7], header[11], header[12]
    red_mask, green_mask, blue_mask, ncolors = header[14], header[15], header[16], header[19]
    assert pixmap_format == 2 and bits_per_pixel in (24, 32), (pixmap_format, bits_per_pixel)
    start = header_size + 12 * ncolors
    rows = numpy.frombuffer(data[start:start + bytes_per_line * height], dtype=numpy.uint8)
    rows = rows.reshape(height, bytes_per_line)[:, :width * (bits_per_pixel // 8)]
    pixels = rows.reshape(height, width, bits_per_pixel // 8).astype(numpy.uint32)
    order = range(pixels.shape[2]) if byte_order == 1 else reversed(range(pixels.shape[2]))
    value = numpy.zeros((height, width), dtype=numpy.uint32)
    for k in order:  # most significant byte first
        value = (value << 8) | pixels[:, :, k]

    def channel(mask):
        shift = (int(mask) & -int(mask)).bit_length() - 1
        return ((value & mask) >> shift).astype(numpy.uint8)

    return numpy.dstack([channel(red_mask), channel(green_mask), channel(blue_mask)])


def write_png(rgb, path):
    h, w, _ = rgb.shape
    image = vtkImageData()
    image.SetDimensions(w, h, 1)
    flat = numpy.ascontiguousarray(rgb[::-1].reshape(-1, 3))  # VTK rows run bottom-up
    image.GetPointData().SetScalars(numpy_to_vtk(flat, deep=1))
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()


env = dict(os.environ, SHAFTRADIOSITY_GUI_MARKER=marker)


def photograph():
    """Starts the GUI on the script, waits for its marker, photographs the screen.
    Returns paraview's exit status when it died first, else None."""
    gui = subprocess.Popen([paraview, "--dr", "--script=" + os.path.join(here, "GuiFirstApply.py")],
                           env=env)
    try:
        deadline = time.time() + 200
        while not os.path.exists(marker):
            if gui.poll() is not None:
                return gui.returncode
            if time.time() > deadline:
                sys.exit("FAIL: no marker from the GUI script within 200 s")
            time.sleep(0.5)
        time.sleep(0.5)  # the marker may be half written
        if open(marker).read().startswith("FAIL"):
            raise SystemExit(open(marker).read())
        time.sleep(4)  # the script ran inside the event loop: let the window repaint
        subprocess.run(["xwd", "-root", "-silent", "-out", xwd_file], check=True)
        return None
    finally:
        gui.kill()
        gui.wait()


died = photograph()
# The X connection of a new window has failed (SIGABRT) while other Xvfb servers
# started and stopped on the same machine: one more try for a death by a
# signal before the script's marker, never for a failed check.
if died is not None and died < 0:
    print("paraview died by signal %d before the marker; retrying once" % -died, flush=True)
    died = photograph()
if died is not None:
    sys.exit("FAIL: paraview exited %d before the script's marker" % died)
report = open(marker).read().strip()
print(report)
if report.startswith("FAIL"):
    sys.exit(report)

rgb = read_xwd(xwd_file)
write_png(rgb, png)
# The render view: where ParaView's background colour (0.32, 0.34, 0.43) is; the
# window's own widgets (icons in the pipeline browser are green) stay out of the counts.
background = (numpy.abs(rgb.astype(int) - numpy.array([82, 87, 110])) <= 2).all(axis=2)
ys, xs = numpy.nonzero(background)
assert len(ys) > 10000, "no render view with ParaView's background in the window"
room = rgb[ys.min():ys.max() + 1, xs.min():xs.max() + 1]
rr, rg, rb = (room[:, :, k].astype(int) for k in range(3))
half = room.shape[1] // 2
is_red = (rr > 60) & (rr > 2 * rg) & (rr > 2 * rb)
is_green = (rg > 40) & (rg > 1.4 * rr) & (rg > 1.4 * rb)
red, green = numpy.count_nonzero(is_red), numpy.count_nonzero(is_green)
left, right = numpy.count_nonzero(is_red[:, :half]), numpy.count_nonzero(is_green[:, half:])
white = numpy.count_nonzero((rr > 245) & (rg > 245) & (rb > 245))
colours = len(numpy.unique(room.reshape(-1, 3), axis=0))
print("screenshot %s: %dx%d; render view %dx%d: %d colours, red %d px (left half %d), "
      "green %d px (right half %d), white %d px"
      % (png, rgb.shape[1], rgb.shape[0], room.shape[1], room.shape[0], colours, red, left,
         green, right, white))
assert red > 2000 and green > 2000, "no red or green wall in the render view"
assert left > 0.9 * red, "the red wall is not on the left: the box is seen from behind"
assert right > 0.9 * green, "the green wall is not on the right"
assert white > 100, "no white light in the room"
assert colours > 300, "too few colours in the room: a flat view, not the lit scene"
print("ok")
