"""Python reference of the Lighting Explorer: scene files, meshes, the float64 lighting
equation and the headless EGL harness that runs the page's own GLSL shaders."""
