"""Benchmarks: the paper's tables and figures, recovery speed, and checker speed."""
