# Sample hulls and scenes are data; the OpenGL viewer is built here when GLFW is found.
