"""The planners' route for `fluxgate solve`, timed by scripts/bench-cli.sh against it.

Reads the readings CSV with pandas, turns them into inclination, azimuth and gravity toolface
with welleng's `sensor_to_survey` (the minimum-set MWD equations, vectorised in numpy), and
writes them with `DataFrame.to_csv` (full round-trip precision, like the CLI):

    python3 scripts/bench-welleng.py readings.csv out.csv
"""
import sys

import pandas as pd
from welleng.interpretation.forward import sensor_to_survey

readings = pd.read_csv(sys.argv[1])
inc, azi, toolface = sensor_to_survey(
    readings[["gx", "gy", "gz"]].to_numpy(), readings[["Fx", "Fy", "Fz"]].to_numpy()
)
pd.DataFrame({"inc": inc, "azi": azi, "toolface": toolface}).to_csv(sys.argv[2], index=False)
