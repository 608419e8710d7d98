#!/usr/bin/env python3
"""Writes the seed corpora fuzz/corpus/<target>/ from the samples and the test data.

Run from anywhere: python3 fuzz/make_corpus.py. The corpora are committed; run this again only
when the sources below change. Every seed stays under 64 KiB (long channel files are cut).
The input formats are described at the top of each fuzz/<target>_fuzz.cpp.
"""
import math
import os
import pathlib
import re
import shutil
import struct

ROOT = pathlib.Path(__file__).resolve().parent.parent
SHARED = ROOT.parent / "shared" / "reference-data"
OUT = ROOT / "fuzz" / "corpus"
LIMIT = 64 * 1024


def write(target, name, data):
    if isinstance(data, str):
        data = data.encode()
    assert len(data) < LIMIT, (target, name, len(data))
    folder = OUT / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_bytes(data)


# ---------------------------------------------------------------------------------------------
# deck: the deck, then "#=== file: NAME" and each file it includes (or names as an occupant
# model), NAME relative to the deck's folder, followed recursively.

REFERENCE = re.compile(r"(?:!include\s+|\bmodel:\s+)([^\s#,}\]]+\.ya?ml)")


def deck_bundle(deck):
    deck = deck.resolve()
    text = deck.read_text()
    parts, seen, queue = [], set(), [deck]
    while queue:
        f = queue.pop(0)
        for m in REFERENCE.finditer(f.read_text()):
            ref = (f.parent / m.group(1)).resolve()
            if ref in seen or not ref.is_file():
                continue
            seen.add(ref)
            parts.append((os.path.relpath(ref, deck.parent), ref.read_text()))
            queue.append(ref)
    for name, content in parts:
        text += ("" if text.endswith("\n") else "\n") + "#=== file: " + name + "\n" + content
    return text


def deck_corpus():
    decks = ["cami-a83-085/deck.yaml", "cami-a83-085/deck-2d.yaml", "far25-561-static-forward/deck.yaml",
             "far25-562-test1/deck.yaml", "far25-562-test2/deck.yaml", "helicopter-troop-seat/deck.yaml",
             "hybrid3-ford-sled-low/deck.yaml", "hybrid3-ford-sled-mid/deck.yaml", "tti-drop-c-1/deck.yaml",
             "tti-drop-f-8/deck.yaml", "tti-drop-m-1/deck.yaml", "tti-drop-m-9/deck.yaml"]
    for d in decks:
        write("deck", "sample-" + d.replace("/deck", "").replace("/", "-"), deck_bundle(ROOT / "samples" / d))
    for d in sorted((ROOT / "tests/data/deck").glob("*.yaml")):
        write("deck", "test-" + d.name, deck_bundle(d))
    malformed = ["bad_joint_type", "belt_unknown_occupant", "child_without_joint", "collinear_corners",
                 "contact_unknown_surface", "deck_is_a_list", "duplicate_key", "empty_file", "include_cycle",
                 "law_missing_parameter", "node_on_rigid_seat", "pulse_not_monotonic", "unknown_parent",
                 "vec3_two_values", "webbing_force_falls", "yaml_syntax", "zero_semi_axis"]
    for m in malformed:
        write("deck", "malformed-" + m + ".yaml", deck_bundle(ROOT / "tests/data/deck/malformed" / (m + ".yaml")))


# ---------------------------------------------------------------------------------------------
# csv: one CSV file.

def csv_corpus():
    for src, name in [(ROOT / "tests/data/testdata/mcycle.csv", "mcycle.csv"),
                      (SHARED / "yeonsoo-p-ISO18571/reference.csv", "iso18571-reference.csv"),
                      (SHARED / "yeonsoo-p-ISO18571/comparison.csv", "iso18571-comparison.csv")]:
        write("csv", name, src.read_bytes())
    rows = "".join(f"{k * 1e-4:.4f}, {20 * math.sin(math.pi * k / 40):.3f}, {1000 * k:.0f}\n" for k in range(41))
    write("csv", "units-comma.csv", "time [s], center.head.accel.x [g], belt.lap_left.force [lbf]\n" + rows)
    write("csv", "units-semicolon.csv", "# lab export\ntime [ms];pelvis.accel.z [m/s^2]\n\n0;0\n1;9.81\n2;-3.5e+01\n")
    write("csv", "tab-no-unit.csv", "time\thead\tchest\n0\t1\t2\n0.001\t3\t4\n0.002\t5\t6\n")
    write("csv", "no-header.csv", "0,1\n0.5,2\n1,4\n")
    write("csv", "bad-time-order.csv", "time [s],x [N]\n0,1\n2,1\n1,1\n")
    write("csv", "crlf.csv", "time [s],neck.force [kN]\r\n0,0.1\r\n0.01,0.2\r\n")


# ---------------------------------------------------------------------------------------------
# isomme: test.mme, "#=== " line, Channel/test.chn, then a "#=== " line before each channel file
# test.001, test.002 ...

def cut_channel(text, samples):
    lines = text.splitlines(keepends=True)
    header = [l for l in lines if ":" in l]
    data = [l for l in lines if ":" not in l][:samples]
    header = [re.sub(r"^(Number of samples\s*:).*", rf"\g<1>{samples}", l) for l in header]
    return "".join(header + data)


def isomme_bundle(mme, chn, channels):
    text = mme
    for part in [chn] + channels:
        text += ("" if text.endswith("\n") else "\n") + "#=== \n" + part
    return text


def isomme_corpus():
    sled = ROOT / "tests/data/testdata/sled"
    mme = (sled / "sled.mme").read_text()
    chn = (sled / "Channel/sled.chn").read_text()
    ch = [(sled / f"Channel/sled.00{k}").read_text() for k in (1, 2, 3)]
    write("isomme", "sled-full", isomme_bundle(mme, chn, [cut_channel(c, 600) for c in ch]))
    write("isomme", "sled-one-channel", isomme_bundle(mme, chn, [cut_channel(ch[0], 200)]))
    write("isomme", "sled-chn-only", isomme_bundle(mme, chn, []))
    write("isomme", "sled-mme-only", mme)
    pyiso = SHARED / "jonaskeller14-pyisomme"
    big = (pyiso / "test.001").read_text()
    write("isomme", "pyisomme-cut", isomme_bundle(mme, (pyiso / "test.CHN").read_text(), [cut_channel(big, 1500)]))
    write("isomme", "pyisomme-short", isomme_bundle(mme, (pyiso / "test.CHN").read_text(), [cut_channel(big, 30)]))
    write("isomme", "novalue-truncated", isomme_bundle(
        mme, chn, [re.sub(r"Sampling interval\s*:.*", "Sampling interval :NOVALUE", cut_channel(ch[1], 50)),
                   cut_channel(ch[2], 20).replace("Number of samples           :20", "Number of samples :40")]))


# ---------------------------------------------------------------------------------------------
# iso18571: header (n_T, n_C as u16; dt_T, dt_C, t_C0, mode, scale_T, scale_C as bytes), then
# int16 samples (fuzz/iso18571_fuzz.cpp).

def curves(ref, cmp, dt_code=0, dt_cmp_code=0, t0_code=128, mode=0):
    def scale_of(values):
        peak = max((abs(v) for v in values), default=0.0) or 1.0
        e = max(-6, min(6, math.ceil(math.log10(peak))))
        return e + 6, 10.0 ** e
    (s_ref, f_ref), (s_cmp, f_cmp) = scale_of(ref), scale_of(cmp)
    head = struct.pack("<HHBBBBBB", len(ref) - 2, len(cmp) - 2, dt_code, dt_cmp_code, t0_code, mode, s_ref, s_cmp)
    q = lambda v, f: max(-32767, min(32767, round(v / f * 32767)))
    return head + struct.pack(f"<{len(ref)}h", *(q(v, f_ref) for v in ref)) + \
        struct.pack(f"<{len(cmp)}h", *(q(v, f_cmp) for v in cmp))


def column(path, index):
    return [float(l.split(",")[index]) for l in path.read_text().splitlines() if l.strip()]


def iso18571_corpus():
    ref = column(SHARED / "yeonsoo-p-ISO18571/reference.csv", 1)
    cmp = column(SHARED / "yeonsoo-p-ISO18571/comparison.csv", 1)
    write("iso18571", "yeonsoo-pair", curves(ref, cmp))
    write("iso18571", "yeonsoo-pair-uniform", curves(ref, cmp, mode=1))
    write("iso18571", "yeonsoo-identical", curves(ref, ref))
    mc = column(ROOT / "tests/data/testdata/mcycle.csv", 2)
    write("iso18571", "mcycle-shifted", curves(mc, mc[5:] + [0.0] * 5, dt_code=3, dt_cmp_code=3))
    pulse = [math.sin(math.pi * k / 99) if k < 100 else 0.0 for k in range(200)]
    write("iso18571", "half-sine-scaled", curves(pulse, [0.8 * v for v in pulse], dt_code=9, dt_cmp_code=9))
    write("iso18571", "half-sine-offset", curves(pulse, pulse, dt_code=9, dt_cmp_code=4, t0_code=140))
    write("iso18571", "zero-reference", curves([0.0] * 50, pulse[:50]))
    write("iso18571", "too-short", curves(pulse[:5], pulse[:5]))


if __name__ == "__main__":
    for target in ("deck", "csv", "isomme", "iso18571"):
        shutil.rmtree(OUT / target, ignore_errors=True)
    deck_corpus()
    csv_corpus()
    isomme_corpus()
    iso18571_corpus()
    for target in ("deck", "csv", "isomme", "iso18571"):
        files = list((OUT / target).iterdir())
        print(f"{target}: {len(files)} seeds, {sum(f.stat().st_size for f in files)} bytes")
