"""Command-line entry points (Hydra); their YAML lives in the repository's top-level ``conf/``."""

from pathlib import Path

CONF_DIR = str(Path(__file__).resolve().parents[2] / "conf")
