"""Tools for the maintainer that the page never serves (benchmarks, diagnosis)."""
