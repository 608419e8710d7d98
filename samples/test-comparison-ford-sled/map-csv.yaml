# The SYNTHETIC test's CSV columns on the run's channels (seatsim report OUT --test test/ford-mid-synthetic.csv --map map-csv.yaml).
decimal: comma
cfc: 180
channels:
  - {test: "Head acceleration, x", sim: driver.head.accel.x}
  - {test: "Chest acceleration, x", sim: driver.chest.accel.x}
  - {test: "Pelvis acceleration, x", sim: driver.pelvis.accel.x}
  - {test: "Lap belt, tension", sim: belt.lap.lap.force, cfc: 60}
  - {test: "Shoulder belt, tension", sim: belt.shoulder.shoulder_left.force, cfc: 60}
