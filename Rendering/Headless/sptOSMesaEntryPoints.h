/**
 * @file sptOSMesaEntryPoints.h
 * @brief Makes VTK 9.1's GLX-built GLEW work on an OSMesa context.
 *
 * Debian's VTK resolves GL entry points through GLEW, which was built for GLX:
 * glewInit() asks glXGetProcAddressARB() for every function and then fails
 * with GLEW_ERROR_NO_GLX_DISPLAY because there is no X display. OSMesa is not
 * dispatched by GLVND, so the pointers GLX hands out do nothing on an OSMesa
 * context. This file interposes both symbols: while an OSMesa context is
 * current, glXGetProcAddress[ARB] answers with OSMesaGetProcAddress and
 * glewInit accepts the GLX-only failure (the GL part has succeeded by then).
 * With no OSMesa context current both forward to the real functions, so a GLX
 * window in the same process is unaffected.
 */
#ifndef sptOSMesaEntryPoints_h
#define sptOSMesaEntryPoints_h

namespace spt
{
///@{
/// The interposers act only while a context registered here is current.
void RegisterOSMesaContext(void* context);
void UnregisterOSMesaContext(void* context);
///@}

/**
 * Checks that the process resolves core GL symbols (glClear, ...) to OSMesa and
 * GLEW's lookups to the interposers above. Returns an empty string when all is
 * well, otherwise a sentence saying what is wrong and how to fix it.
 */
const char* CheckOSMesaEntryPoints();

///@{
/**
 * The same bridging for EGL contexts (vtkHeadlessEGLRenderWindow): while a
 * registered EGL context is current, the glXGetProcAddress interposers answer
 * with the eglGetProcAddress given here and glewInit accepts the missing GLX
 * display. libEGL is loaded at run time, hence the function pointers.
 */
using EGLCurrentContextFunction = void* (*)();
using EGLProcAddressFunction = void (*(*)(const char*))();
void RegisterEGLContext(
  void* context, EGLCurrentContextFunction currentContext, EGLProcAddressFunction procAddress);
void UnregisterEGLContext(void* context);
///@}

/**
 * Checks that GLEW's lookups reach the interposers above (sptRenderingHeadless
 * loaded before VTK's OpenGL library). Empty when all is well, otherwise a
 * sentence saying what is wrong.
 */
const char* CheckGlewInterposed();
}

#endif
