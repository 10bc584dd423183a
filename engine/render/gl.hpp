#pragma once
// The renderer's one way to reach OpenGL: prototypes for every entry point, resolved at link
// time. The window binary links libGL (GLVND dispatch, which also serves EGL contexts); the test
// binaries link libOSMesa. Never link both into one executable (see DESIGN.md).
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
