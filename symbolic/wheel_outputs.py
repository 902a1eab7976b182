"""Per-wheel outputs of the spatial vehicles: wheel loads, lateral forces, derailment quotients Q/P, unloading
ratios Delta P / P_mean, creepages, contact geometry and the lateral axle force
(docs/model/wheel-rail.md#spatial-contact)."""
from __future__ import annotations

from . import vehicle, wheel_rail, wheel_rail_spatial
from .system import Output

OUTPUT_TEXT = {
    "wheel_load": ("N", "Vertical wheel-rail force P on the wheel, tread and flange"),
    "wheel_lateral_force": ("N", "Lateral wheel-rail force on the wheel, tread and flange, + to the left"),
    "derailment_quotient": ("1", "Q/P: the lateral force the wheel puts on the rail, outwards, over P"),
    "wheel_unloading_ratio": ("1", "Delta P / P_mean: the wheel's load below the mean of its axle's two"),
    "normal_force": ("N", "Normal force along the tread contact's normal"),
    "flange_normal_force": ("N", "Normal force along the flange contact's normal"),
    "creepage_longitudinal": ("1", "Longitudinal creepage xi_x at the tread contact"),
    "creepage_lateral": ("1", "Lateral creepage xi_y in the tread contact's plane"),
    "creepage_spin": ("1/m", "Spin creepage phi at the tread contact"),
    "contact_angle": ("rad", "Contact angle gamma of the tread contact, + towards the flange"),
    "contact_lateral_position": ("m", "Lateral position of the tread contact point from the track centre line"),
    "rolling_radius": ("m", "Rolling radius at the tread contact"),
}


def zone_sum(contact, output: str):
    """An output of the wheel's contact law summed over its zones (tread and flange)."""
    return sum(inter.output_symbol(output) for inter in contact.interactions.values())


def wheel_quantities(contact, side: str) -> dict:
    """Per-wheel output expressions of a :class:`~tmdyn.symbolic.wheel_rail_spatial.WheelContact`."""
    sign = wheel_rail_spatial.SIDES[side]
    tread, read = contact.interactions["tread"], contact.readings["tread"]
    load, lateral = zone_sum(contact, "force_z"), zone_sum(contact, "force_y")
    return {"wheel_load": load, "wheel_lateral_force": lateral,
            "derailment_quotient": -sign * lateral / (load + wheel_rail.TINY_LOAD),
            "normal_force": tread.output_symbol("normal_force"),
            "flange_normal_force": contact.interactions["flange"].output_symbol("normal_force"),
            "creepage_longitudinal": tread.output_symbol("creepage_longitudinal"),
            "creepage_lateral": tread.output_symbol("creepage_lateral"),
            "creepage_spin": tread.output_symbol("creepage_spin"),
            "contact_angle": read["contact_angle"], "contact_lateral_position": read["contact_lateral"],
            "rolling_radius": vehicle.WHEEL_RADIUS.symbol + read["rolling_radius_increase"]}


def axle_quantities(contacts: dict) -> tuple[dict, object]:
    """({side: the wheel's quantities of OUTPUT_TEXT}, the lateral axle force) of one wheelset's two wheels
    (``contacts``: side -> WheelContact); the unloading ratio is against the mean of the two wheel loads."""
    per_side = {side: wheel_quantities(contacts[side], side) for side in wheel_rail_spatial.SIDES}
    mean = (per_side["left"]["wheel_load"] + per_side["right"]["wheel_load"]) / 2
    for values in per_side.values():
        values["wheel_unloading_ratio"] = (mean - values["wheel_load"]) / (mean + wheel_rail.TINY_LOAD)
    return per_side, per_side["left"]["wheel_lateral_force"] + per_side["right"]["wheel_lateral_force"]


def per_wheel_outputs(wheelsets: dict) -> list[Output]:
    """The per-wheel outputs over the wheelsets (dims wheelset); ``wheelsets`` maps j to its contacts (side ->
    WheelContact), in wheelset order."""
    columns: dict = {}
    axle_forces = []
    for contacts in wheelsets.values():
        per_side, axle_force = axle_quantities(contacts)
        for side, values in per_side.items():
            for key in OUTPUT_TEXT:
                columns.setdefault((key, side), []).append(values[key])
        axle_forces.append(axle_force)
    outs = [Output(f"{key}_{side}", OUTPUT_TEXT[key][0], f"{OUTPUT_TEXT[key][1]}, {side} wheels", values,
                   ("wheelset",)) for (key, side), values in columns.items()]
    outs.append(Output("axle_lateral_force", "N", "Lateral force of the rails on each wheelset, + to the left",
                       axle_forces, ("wheelset",)))
    return outs
