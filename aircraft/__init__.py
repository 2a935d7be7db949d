"""Aircraft definitions (YAML data files beside this module) and their loader."""

from pathlib import Path

from .model import Aircraft, Condition, ElevatorMap, TrimPoint, load_aircraft

AIRCRAFT_DIR = Path(__file__).parent
B737 = AIRCRAFT_DIR / "b737_approach.yaml"

__all__ = ["AIRCRAFT_DIR", "B737", "Aircraft", "Condition", "ElevatorMap", "TrimPoint",
           "load_aircraft"]
