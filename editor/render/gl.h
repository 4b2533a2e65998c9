#pragma once
/// The one way editor code reaches OpenGL: the glad 2 loader (GL 3.3 core) generated at configure time.
/// Never call libGL's or libOSMesa's own gl* symbols: both libraries export them, and the wrong one
/// silently draws nothing. Whoever makes a context current loads glad (see OffscreenContext, runWindow).
#include <glad/gl.h>
