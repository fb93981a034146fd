"""A window that cannot get a working GL context is an error that says why,
never a crash. Each case runs in a fresh interpreter with DISPLAY unset (the
load order is per process) and must exit normally with the expected message:

- `import vtk` before vtkspt: the import warns, vtkspt.NewRenderWindow()
  raises vtkspt.HeadlessRenderingError, the factory returns None with a VTK
  error, all naming the cause (VTK's OpenGL library loaded first) and the fix;
- the same with only vtkmodules.vtkRenderingOpenGL2 imported first;
- no OpenGL 3.2 core context (MESA_GL_VERSION_OVERRIDE=2.1 makes llvmpipe
  refuse one): Render() reports it, draws nothing, reading the window back
  warns instead of crashing, and the process goes on;
- SPT_RENDER_WINDOW=glx without DISPLAY: HeadlessRenderingError.
"""
import os
import subprocess
import sys

CASES = {
    "vtk imported first": ("""
import warnings
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    import vtk
    import vtkspt
print("WARNING:", [str(w.message) for w in caught if w.category is RuntimeWarning])
try:
    vtkspt.NewRenderWindow()
    print("NO EXCEPTION")
except vtkspt.HeadlessRenderingError as error:
    print("RAISED:", error)
print("FACTORY:", vtkspt.vtkOffscreenRenderWindowFactory.NewRenderWindow())
""", ["WARNING: [\"vtkspt cannot render without an X server in this process: VTK's OpenGL",
      "RAISED: no osmesa render window: VTK's OpenGL library was loaded before vtkspt",
      "import vtkspt first",
      "No osmesa window: VTK's OpenGL library (libvtkRenderingOpenGL2) was loaded before",
      "FACTORY: None"]),
    "vtkRenderingOpenGL2 imported first": ("""
import vtkmodules.vtkRenderingOpenGL2
import vtkspt
try:
    vtkspt.NewRenderWindow()
    print("NO EXCEPTION")
except vtkspt.HeadlessRenderingError as error:
    print("RAISED:", error)
""", ["RAISED: no osmesa render window: VTK's OpenGL library was loaded before vtkspt"]),
    "no OpenGL 3.2 core context": ("""
import os
os.environ["MESA_GL_VERSION_OVERRIDE"] = "2.1"  # an OpenGL too old for VTK
import vtkspt
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkWindowToImageFilter
window = vtkspt.NewRenderWindow()
window.AddRenderer(vtkRenderer())
window.SetSize(8, 8)
window.Render()
print("MAPPED:", window.GetMapped())
grab = vtkWindowToImageFilter()
grab.SetInput(window)
grab.Update()
print("READ BACK:", grab.GetOutput().GetDimensions())
""", ["OSMesaCreateContextAttribs failed to create an OpenGL 3.2 core context",
      "(MESA_GL_VERSION_OVERRIDE=2.1): this window cannot render", "MAPPED: 0",
      "called before window is ready for rendering", "READ BACK: (8, 8, 1)"]),
    "glx without an X server": ("""
import os
os.environ["SPT_RENDER_WINDOW"] = "glx"
import vtkspt
try:
    vtkspt.NewRenderWindow()
    print("NO EXCEPTION")
except vtkspt.HeadlessRenderingError as error:
    print("RAISED:", error)
""", ["RAISED: no glx render window: SPT_RENDER_WINDOW=glx needs an X server"]),
}

environment = dict(os.environ)
environment.pop("DISPLAY", None)
environment.pop("SPT_RENDER_WINDOW", None)
failures = []
for name, (script, expected) in CASES.items():
    run = subprocess.run([sys.executable, "-c", script], env=environment, timeout=120,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    missing = [text for text in expected if text not in run.stdout]
    ok = run.returncode == 0 and not missing and "NO EXCEPTION" not in run.stdout
    print("%s: %s (exit status %d)" % ("ok" if ok else "FAILED", name, run.returncode))
    if not ok:
        print("  missing from the output:", missing)
        print("  output:\n" + run.stdout)
        failures.append(name)
sys.exit(1 if failures else 0)
