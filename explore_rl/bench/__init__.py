"""Benchmarks that print figures and save them as JSON: ``python -m explore_rl.bench env|reward``."""
