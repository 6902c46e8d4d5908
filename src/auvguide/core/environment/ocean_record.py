"""The ocean model's settings record from a validated mission (``ocean.OceanSettings``).

No file is read here: a gridded field's arrays are the state's (``ocean.make_ocean_state``),
read by ``auvguide.ocean``; the record keeps the file's path, origin and start time.
"""

import math

import numpy as np

from ..records import make_record
from .ocean import PATH_BYTES, OceanSettings
from .profile import LOG_LAYER, MAX_TABLE, NO_PROFILE, POWER_LAW, TABLE
from .uniform import current_record
from .waves import JONSWAP, MAX_WAVES, PIERSON_MOSKOWITZ, realise_sea

PROFILE_CODES = {"power_law": POWER_LAW, "log_layer": LOG_LAYER, "table": TABLE}
SPECTRUM_CODES = {"jonswap": JONSWAP, "pierson_moskowitz": PIERSON_MOSKOWITZ}

__all__ = ["ocean_record"]


def ocean_record(current, profile=None, waves=None, grid_path="", origin=None, start=math.nan):
    """OceanSettings from the mission's sections.

    Parameters
    ----------
    current : section.Current
        The uniform part (its processes; ``model`` is ignored: a process with neither rate nor
        noise is constant).
    profile : ocean_section.CurrentProfile or None
    waves : ocean_section.Waves or None
    grid_path : str
        The gridded field's file ("" for none).
    origin : tuple of float or None
        (latitude, longitude) deg of the NED origin for a latitude/longitude grid.
    start : float
        The run's t = 0 in the file's time, s since 1970 (NaN: the file's first time).
    """
    uniform = current_record(current.model_copy(update={"model": "gauss_markov"}))
    values = {name: np.zeros(OceanSettings[name].shape) for name in OceanSettings.names if name != "uniform"}
    values.update(uniform=uniform, profile=NO_PROFILE, gridded=bool(grid_path), grid_start=start)
    values["grid_origin"] = np.array(origin if origin is not None else (math.nan, math.nan), dtype=float)
    raw = grid_path.encode()
    if len(raw) >= PATH_BYTES:
        raise ValueError(f"the grid file's path is longer than {PATH_BYTES - 1} bytes")
    values["grid_path"] = np.frombuffer(raw.ljust(PATH_BYTES, b"\0"), dtype=np.uint8)
    if profile is not None:
        values.update(
            profile=PROFILE_CODES[profile.shape],
            reference_speed=profile.speed_m_s,
            profile_direction=math.radians(profile.direction_deg),
            reference_depth=profile.reference_depth_m,
            water_depth=profile.water_depth_m,
            exponent=profile.exponent,
            roughness=profile.roughness_m,
            n_table=len(profile.depths_m),
        )
        table_depth, table_velocity = np.zeros(MAX_TABLE), np.zeros((MAX_TABLE, 3))
        if profile.depths_m:
            table_depth[: len(profile.depths_m)] = profile.depths_m
            table_velocity[: len(profile.velocity_m_s)] = profile.velocity_m_s
        values.update(table_depth=table_depth, table_velocity=table_velocity)
    values["wave_depth"] = math.inf
    if waves is not None:
        depth = math.inf if waves.water_depth_m is None else waves.water_depth_m
        sea = realise_sea(
            waves.significant_height_m,
            waves.peak_period_s,
            waves.components,
            SPECTRUM_CODES[waves.spectrum],
            waves.peak_enhancement,
            math.radians(waves.direction_deg),
            waves.spreading,
            depth,
            waves.seed,
        )
        n = waves.components
        pad = lambda a: np.concatenate([a, np.zeros(MAX_WAVES - n)])
        values.update(
            n_waves=n,
            wave_depth=depth,
            wave_amplitude=pad(sea["amplitude"]),
            wave_omega=pad(sea["omega"]),
            wave_k=pad(sea["k"]),
            wave_cos=pad(np.cos(sea["direction"])),
            wave_sin=pad(np.sin(sea["direction"])),
            wave_phase=pad(sea["phase"]),
            wave_e2=pad(sea["e2"]),
            wave_inv=pad(1.0 / (1.0 - sea["e2"])),
        )
    return make_record(OceanSettings, **values)
