"""At what depth do waves stop mattering? The REMUS 100 transect under sea state 4
(remus100-transect-waves) run at several depths, against the same transect in calm water.

Prints, per depth, the RMS and largest depth error, the RMS pitch and the RMS stern-plane
angle over the transect's straight leg (after the first 200 m), and the wave particle speed's
RMS at the vehicle (the v_c columns). docs/ocean.md, "Findings".

    python examples/ocean_depth_study.py
"""

import numpy as np

from auvguide.batch import variant
from auvguide.sim import allocate, run_kernel

DEPTHS_M = (3.0, 6.0, 10.0, 15.0, 25.0)


def transect(depth, calm=False):
    changes = {
        "waypoints_m": [[0.0, 0.0, depth], [0.0, 200.0, depth], [0.0, 1000.0, depth]],
        "initial_state.position_m": [0.0, 0.0, depth],
    }
    if calm:
        changes["waves.significant_height_m"] = 1e-9
    m = variant("remus100-transect-waves", changes)
    rec, out = allocate(m)
    _, _, n = run_kernel(m, rec, out)
    x, v_c, fins = rec.x[:n], rec.v_c[:n], rec.actuators[:n]  # fins: COLUMNS of core/actuators/fins.py
    leg = x[:, 1] > 250.0
    dz = x[leg, 2] - depth
    return {
        "rms_depth_error_m": float(np.sqrt(np.mean(dz**2))),
        "max_depth_error_m": float(np.abs(dz).max()),
        "rms_pitch_deg": float(np.degrees(np.sqrt(np.mean(x[leg, 4] ** 2)))),
        "rms_stern_plane_deg": float(np.degrees(np.sqrt(np.mean(fins[leg, 4] ** 2)))),
        "rms_wave_speed_m_s": float(np.sqrt(np.mean(np.sum(v_c[leg] ** 2, axis=1)))),
    }


def main():
    print(f"{'depth':>6} {'rms dz':>8} {'max dz':>8} {'rms pitch':>10} {'rms planes':>11} {'rms |v_w|':>10}")
    for label, depth, calm in [("calm 3", 3.0, True)] + [(f"{d:g}", d, False) for d in DEPTHS_M]:
        r = transect(depth, calm)
        print(
            f"{label:>6} {r['rms_depth_error_m']:8.3f} {r['max_depth_error_m']:8.3f} {r['rms_pitch_deg']:10.2f} "
            f"{r['rms_stern_plane_deg']:11.2f} {r['rms_wave_speed_m_s']:10.3f}"
        )


if __name__ == "__main__":
    main()
