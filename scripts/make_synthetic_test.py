#!/usr/bin/env python3
"""Writes samples/test-comparison-ford-sled/: the worked test-comparison sample with its
SYNTHETIC test data (docs/test-comparison.md 0).

There is no measured sled test for this sample, so the "test" is made, deterministically:
  1. seatsim runs samples/hybrid3-ford-sled-mid with one parameter perturbed (the seat cushion's
     friction coefficient 0.62 -> 0.50), without frames;
  2. `seatsim export --iso-mme` writes that run's channels;
  3. five of them (head, chest and pelvis x acceleration, lap and shoulder belt tension) are
     resampled linearly from 5 kHz to 10 kHz (a lab's rate) and given noise: uniform, +-1.5 % of
     each channel's peak, from a fixed-seed linear congruential generator (the same bytes every
     time), unfiltered;
  4. the same samples are written twice: as an ISO-MME test (test/ford-mid-synthetic.mme with
     Channel/) and as a European lab CSV (test/ford-mid-synthetic.csv: ';' separators, decimal
     commas, quoted headers with units in brackets, time in ms);
  5. deck.yaml is the mid deck with the ISO-MME test mapped in `test_data`, and map-csv.yaml
     maps the CSV's columns for `seatsim report OUT --test`.

Run from the repository root after building: python3 scripts/make_synthetic_test.py [build/app/seatsim]
"""
import pathlib
import shutil
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
SOURCE = ROOT / "samples" / "hybrid3-ford-sled-mid" / "deck.yaml"
SAMPLE = ROOT / "samples" / "test-comparison-ford-sled"
NAME = "ford-mid-synthetic"
PERTURBATION = "contacts.0.friction.coefficient=0.50"   # seat cushion / lower torso, 0.62 in the deck
RATE = 10000.0                                          # Hz, the synthetic test's sampling rate
NOISE = 0.015                                           # of each channel's peak
NOTE = ("SYNTHETIC TEST DATA, not a measurement: a seatsim run of samples/hybrid3-ford-sled-mid with the seat "
        "cushion friction 0.50 instead of 0.62, resampled to 10 kHz with deterministic noise "
        "(scripts/make_synthetic_test.py)")

# (code of the export, name in the CSV, seatsim channel the deck maps it on, CSV unit, factor from the ISO unit)
CHANNELS = [
    ("11HEAD0000H3ACX0", "Head acceleration, x", "driver.head.accel.x", "g", 1.0),
    ("11CHST0000H3ACX0", "Chest acceleration, x", "driver.chest.accel.x", "g", 1.0),
    ("11PELV0000H3ACX0", "Pelvis acceleration, x", "driver.pelvis.accel.x", "g", 1.0),
    ("11SEBEB60000FOR0", "Lap belt, tension", "belt.lap.lap.force", "kN", 1e-3),
    ("11SEBEB30000FOR0", "Shoulder belt, tension", "belt.shoulder.shoulder_left.force", "kN", 1e-3),
]


class Lcg:
    """Numerical Recipes' 32-bit LCG: the same sequence on every machine and Python."""

    def __init__(self, seed):
        self.state = seed

    def uniform(self):  # in [-1, 1)
        self.state = (1664525 * self.state + 1013904223) % 2**32
        return self.state / 2**31 - 1.0


def read_channel(path):
    header, samples = {}, []
    for line in path.read_text().splitlines():
        if ":" in line and not samples:
            key, value = line.split(":", 1)
            header[key.strip()] = value.strip()
        else:
            samples.append(float(line))
    return header, samples


def exported(folder):
    """code -> (unit, t0, dt, samples) of an ISO-MME export."""
    out = {}
    for f in sorted((folder / "Channel").iterdir()):
        if f.suffix.lower() in (".chn",) or not f.suffix[1:].isdigit():
            continue
        h, s = read_channel(f)
        out[h["Channel code"]] = (h["Unit"], float(h["Time of first sample"]), float(h["Sampling interval"]), s)
    return out


def resample(t0, dt, samples, rate):
    n = int(round((len(samples) - 1) * dt * rate)) + 1
    out = []
    for k in range(n):
        x = k / rate / dt
        i = min(int(x), len(samples) - 2)
        w = x - i
        out.append((1 - w) * samples[i] + w * samples[i + 1])
    return out


def fmt(v):
    return "%.6g" % v


def write_isomme(folder, channels, n):
    (folder / "Channel").mkdir(parents=True)
    (folder / f"{NAME}.mme").write_text(
        "Data format edition number :1.6\n"
        "Laboratory name :NOVALUE (synthetic test data made by seatsim, no laboratory)\n"
        f"Laboratory test ref. number :{NAME}\n"
        "Title :SYNTHETIC test data - Hybrid III 50th, Ford sled, mid severity\n"
        "Type of the test :synthetic (not a measurement)\n"
        f"Comments :{NOTE}\n"
        "Number of test objects :1\n")
    chn = f"Data format edition number :1.6\nNumber of channels :{len(channels)}\n"
    for k, (code, name, _, unit, values) in enumerate(channels, 1):
        chn += f"Name of channel {k:03d} :{code} / {name} (synthetic)\n"
        text = (f"Data format edition number :1.6\nLaboratory channel code :NOVALUE\nChannel code :{code}\n"
                f"Name of the channel :{name} (SYNTHETIC TEST DATA)\nUnit :{unit}\nChannel frequency class :NOVALUE\n"
                f"Time of first sample :0\nSampling interval :{fmt(1 / RATE)}\nNumber of samples :{n}\n")
        text += "".join(fmt(v) + "\n" for v in values)
        (folder / "Channel" / f"{NAME}.{k:03d}").write_text(text)
    (folder / "Channel" / f"{NAME}.chn").write_text(chn)


def write_csv(path, channels, n):
    lines = ["# " + NOTE,
             ";".join(['"Time [ms]"'] + [f'"{name} [{csv_unit}]"' for _, name, _, csv_unit, _ in channels])]
    for k in range(n):
        cells = [fmt(1000.0 * k / RATE)] + [fmt(values[k]) for *_, values in channels]
        lines.append(";".join(c.replace(".", ",") for c in cells))
    path.write_text("\r\n".join(lines) + "\r\n")  # as a Windows lab export


def write_deck(channels):
    deck = SOURCE.read_text()
    deck = deck.replace("title: Hybrid III 50th, Ford sled, mid severity (27.5 g)",
                        "title: Hybrid III 50th, Ford sled, mid severity (27.5 g), against SYNTHETIC test data", 1)
    deck = deck.replace("description: >\n",
                        "description: >\n  WORKED TEST-COMPARISON SAMPLE WITH SYNTHETIC TEST DATA: the test files in test/ are not a "
                        "measurement\n  but a seatsim run with the seat cushion friction 0.50 instead of 0.62, resampled to "
                        "10 kHz\n  with deterministic noise (scripts/make_synthetic_test.py). The model below is the "
                        "mid sample's.\n", 1)
    deck = deck.replace("output:\n", "output:\n  frames: false                       # the sample's point is the comparison\n", 1)
    header = ("# GENERATED by scripts/make_synthetic_test.py from ../hybrid3-ford-sled-mid/deck.yaml: do not edit.\n"
              "# The test data is SYNTHETIC (see the description).\n")
    deck = header + deck + "\n# SYNTHETIC test data (ISO-MME), mapped onto the run's channels; both curves filtered alike.\ntest_data:\n"
    deck += f"  - file: test/{NAME}.mme\n    cfc: 180\n    channels:\n"
    for code, _, sim, *_ in channels:
        deck += f"      - {{test: {code}, sim: {sim}" + (", cfc: 60" if "SEBE" in code else "") + "}\n"
    (SAMPLE / "deck.yaml").write_text(deck)
    m = "# The SYNTHETIC test's CSV columns on the run's channels (seatsim report OUT --test test/%s.csv --map map-csv.yaml).\n" % NAME
    m += "decimal: comma\ncfc: 180\nchannels:\n"
    for code, name, sim, *_ in channels:
        m += f"  - {{test: \"{name}\", sim: {sim}" + (", cfc: 60" if "SEBE" in code else "") + "}\n"
    (SAMPLE / "map-csv.yaml").write_text(m)


def main():
    seatsim = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "build" / "app" / "seatsim")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        subprocess.run([seatsim, "run", str(SOURCE), "-o", str(tmp / "run"), "-q", "--no-frames", "--set", PERTURBATION],
                       check=True)
        subprocess.run([seatsim, "export", str(tmp / "run"), "--iso-mme", str(tmp / "iso"), "-q"], check=True)
        found = exported(tmp / "iso")
        noise = Lcg(20261224)
        channels = []
        for code, name, sim, csv_unit, factor in CHANNELS:
            unit, t0, dt, samples = found[code]
            values = resample(t0, dt, samples, RATE)
            peak = max(abs(v) for v in values)
            values = [v + NOISE * peak * noise.uniform() for v in values]
            iso_unit = unit
            channels.append((code, name, sim, csv_unit, [v * factor for v in values], iso_unit, values))
        n = len(channels[0][4])
        test = SAMPLE / "test"
        shutil.rmtree(test, ignore_errors=True)
        write_isomme(test, [(c, nm, s, iu, v) for c, nm, s, _, _, iu, v in channels], n)
        write_csv(test / f"{NAME}.csv", [(c, nm, s, cu, cv) for c, nm, s, cu, cv, _, _ in channels], n)
        write_deck(channels)


if __name__ == "__main__":
    main()
