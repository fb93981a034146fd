/* A libOSMesa.so.8 with OSMesa's entry points and no GL: the benchmark bundle
 * (scripts/bundle-bench) ships it instead of Mesa's, which brings LLVM and Z3
 * (150 MB) that a GPU node has no use for. It also exports no gl* symbol, so
 * VTK's direct GL calls bind to GLVND's libOpenGL/libGL, which reach the GPU
 * driver's EGL context (Mesa's libOSMesa would take them into its own
 * dispatch, which only Mesa's drivers serve). Every call fails: the OSMesa
 * window then reports that OSMesa cannot be had, and EGL is the window to use.
 */
#include <stddef.h>

typedef void* OSMesaContext;
typedef void (*OSMESAproc)(void);

__attribute__((visibility("default"))) OSMesaContext OSMesaCreateContextAttribs(
  const int* attributes, OSMesaContext share)
{
  (void)attributes;
  (void)share;
  return NULL;
}

__attribute__((visibility("default"))) void OSMesaDestroyContext(OSMesaContext context)
{
  (void)context;
}

__attribute__((visibility("default"))) unsigned char OSMesaMakeCurrent(
  OSMesaContext context, void* buffer, int type, int width, int height)
{
  (void)context;
  (void)buffer;
  (void)type;
  (void)width;
  (void)height;
  return 0;
}

__attribute__((visibility("default"))) OSMesaContext OSMesaGetCurrentContext(void)
{
  return NULL;
}

__attribute__((visibility("default"))) OSMESAproc OSMesaGetProcAddress(const char* name)
{
  (void)name;
  return NULL;
}
