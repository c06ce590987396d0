"""Shared pytest set-up: the tests' helper module lives beside this file."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
