"""What the steady-running tests of the locomotive share: the unit's mass and its longitudinal coordinates."""
from __future__ import annotations

import numpy as np


def unit_mass(p) -> float:
    """Car body, two bogies, four wheelsets and four motors (rotor and housing) [kg]."""
    return p["carbody_mass"] + 2 * p["bogie_mass"] + 4 * p["wheelset_mass"] + 4 * (p["rotor_mass"] + p["housing_mass"])


def longitudinal(model):
    """Indices of the unit's x coordinates and their sign in the vehicle frame (motors are turned by 180 deg)."""
    names = model.state_names
    idx = [i for i, s in enumerate(model.manifest["states"]) if s["name"].endswith("_x") and s["unit"] == "m"]
    sign = np.array([-1.0 if names[i].startswith(("rotor_", "housing_")) else 1.0 for i in idx])
    return np.array(idx), sign
