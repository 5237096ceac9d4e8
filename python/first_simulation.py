"""The plant FMU alone in fmpy: the BlueROV2 Heavy, at rest at 5 m depth, pushed with 20 N."""

from fmpy import simulate_fmu

result = simulate_fmu(
    "fmus/RovPlant.fmu",
    stop_time=20.0,
    output_interval=0.1,
    start_values={"tau[1]": 20.0, "eta0[3]": 5.0},  # surge force (N), initial depth (m)
    output=["eta[1]", "eta[3]", "nu[1]"],  # north x (m), depth z (m), surge speed u (m/s)
)
t, x, z, u = result[-1]
print(f"after {t:g} s: x = {x:.3f} m, z = {z:.3f} m, u = {u:.3f} m/s")
