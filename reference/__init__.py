"""Python reference of the Lighting Explorer: scene files, meshes, the float64 lighting equation,
the reference renderer and the truth engine. The harnesses and tools are in reference/tools/."""
