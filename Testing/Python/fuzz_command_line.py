#!/usr/bin/python3
"""Hostile and damaged photographs through accent-pencil, under a time and memory limit.

    fuzz_command_line.py ACCENT_PENCIL WORK_DIR [--cases N] [--seed S]

From small copies of the shipped photographs as PNG, JPEG and TIFF, it makes N mutated
files with a fixed seed (truncations, bit flips, byte runs, header edits that claim huge
or zero sizes, with the PNG checksum fixed so the header is believed) and draws each one.
Every run must end by itself within the time limit, with no signal (a crash) and status
0 or 1. A file that is surely broken (cut short, or a header claiming a zero or huge
size) must give 1 and a message; a failed run must not leave an output file. Bit flips
inside compressed pixel data can decode to a valid, different picture: exit 0 is allowed
there, with an output. Prints a summary; exits 1 listing the failures.
"""
import argparse
import os
import random
import resource
import struct
import subprocess
import sys
import zlib
from concurrent.futures import ThreadPoolExecutor

import vtk

SOURCE = os.environ.get("ACCENTPENCIL_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SECONDS = 60
MEMORY = 3 << 30  # address space of each run


def small_copies(work):
    """320 x 240 copies of a few shipped photographs in each format: (name, bytes)."""
    copies = []
    for photo in ("chelsea.png", "boats.jpg", "astronaut.png"):
        reader = vtk.vtkImageReader2Factory.CreateImageReader2(os.path.join(SOURCE, "Data", "Photographs", photo))
        reader.SetFileName(os.path.join(SOURCE, "Data", "Photographs", photo))
        resize = vtk.vtkImageResize()
        resize.SetInputConnection(reader.GetOutputPort())
        resize.SetOutputDimensions(320, 240, 1)
        for extension, writer in ((".png", vtk.vtkPNGWriter()), (".jpg", vtk.vtkJPEGWriter()),
                                  (".tif", vtk.vtkTIFFWriter())):
            path = os.path.join(work, os.path.splitext(photo)[0] + extension)
            writer.SetInputConnection(resize.GetOutputPort())
            writer.SetFileName(path)
            writer.Write()
            with open(path, "rb") as f:
                copies.append((os.path.basename(path), f.read()))
    # A JPEG as shipped, too: libjpeg decodes this one cut short with its missing part
    # grey (and only warns), where it refuses the small copies cut short.
    with open(os.path.join(SOURCE, "Data", "Photographs", "boats.jpg"), "rb") as f:
        copies.append(("boats-as-shipped.jpg", f.read()))
    return copies


def fix_png_crcs(data):
    """Recompute every chunk's CRC, so a header edit is believed rather than rejected."""
    out, at = bytearray(data[:8]), 8
    while at + 12 <= len(data):
        length = struct.unpack(">I", data[at:at + 4])[0]
        if at + 12 + length > len(data):
            out += data[at:]
            return bytes(out)
        body = data[at + 4:at + 8 + length]
        out += data[at:at + 8 + length] + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)
        at += 12 + length
    return bytes(out + data[at:])


def header_edit(name, data, rng):
    """The same file claiming a zero or a huge size in its header (surely broken)."""
    width, height = rng.choice([(0, 90), (120, 0), (60000, 50000), (2 ** 31 - 1, 2), (1 << 20, 1 << 20)])
    data = bytearray(data)
    if name.endswith(".png"):
        data[16:24] = struct.pack(">II", width, height)
        return fix_png_crcs(bytes(data))
    if name.endswith(".jpg"):
        at = 2
        while at + 9 < len(data):  # to the frame header
            marker, length = data[at + 1], struct.unpack(">H", data[at + 2:at + 4])[0]
            if 0xC0 <= marker <= 0xCF and marker not in (0xC4, 0xC8, 0xCC):
                data[at + 5:at + 9] = struct.pack(">HH", min(height, 65535), min(width, 65535))
                break
            at += 2 + length
        return bytes(data)
    # TIFF (little-endian from vtkTIFFWriter): the ImageWidth and ImageLength entries.
    little = data[:2] == b"II"
    fmt = "<" if little else ">"
    ifd = struct.unpack(fmt + "I", data[4:8])[0]
    count = struct.unpack(fmt + "H", data[ifd:ifd + 2])[0]
    for e in range(count):
        at = ifd + 2 + 12 * e
        tag, kind = struct.unpack(fmt + "HH", data[at:at + 4])
        if tag in (256, 257):
            value = width if tag == 256 else height
            if kind == 3:
                data[at + 8:at + 10] = struct.pack(fmt + "H", min(value, 65535))
            else:
                data[at + 8:at + 12] = struct.pack(fmt + "I", value)
    return bytes(data)


def mutate(name, data, rng):
    """(kind, bytes, surely_broken)."""
    kind = rng.choice(["truncate", "truncate", "flip", "flip", "run", "header"])
    if kind == "truncate":
        return kind, data[:rng.randrange(0, len(data) - 16)], True
    if kind == "header":
        return kind, header_edit(name, data, rng), True
    data = bytearray(data)
    if kind == "flip":
        for _ in range(rng.randint(1, 8)):
            at = rng.randrange(len(data))
            data[at] ^= 1 << rng.randrange(8)
    else:  # a run of random or constant bytes somewhere
        at = rng.randrange(len(data))
        n = rng.randint(1, 64)
        fill = rng.choice([None, 0x00, 0xFF])
        for k in range(at, min(len(data), at + n)):
            data[k] = rng.randrange(256) if fill is None else fill
    return kind, bytes(data), False


# AddressSanitizer reserves terabytes of address space: under it, its own allocation limit
# (ASAN_OPTIONS max_allocation_size_mb, see CMakePresets.json) stands in.
SANITIZED = os.environ.get("ACCENTPENCIL_SANITIZED") == "1"


def limit_resources():
    if not SANITIZED:
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def run_case(tool, work, index, name, kind, data, surely_broken):
    stem = f"case{index:03d}_{kind}_{name}"
    path = os.path.join(work, stem)
    output = os.path.join(work, stem + ".out.png")
    with open(path, "wb") as f:
        f.write(data)
    try:
        done = subprocess.run([tool, path, "-o", output, "--quiet"], capture_output=True, text=True,
                              timeout=SECONDS, preexec_fn=limit_resources)
    except subprocess.TimeoutExpired:
        return stem, f"no end within {SECONDS} s (a hang)"
    rc, err = done.returncode, done.stderr
    if rc < 0:
        return stem, f"killed by signal {-rc}"
    if rc not in (0, 1):
        return stem, f"exit {rc}: {err.strip()[-300:]}"
    if surely_broken and rc == 0:
        return stem, "exit 0 on a broken file"
    if rc == 1 and "accent-pencil: " not in err:
        return stem, "exit 1 without a message"
    if rc == 1 and os.path.exists(output):
        return stem, "a failed run left an output"
    if rc == 0 and not os.path.exists(output):
        return stem, "exit 0 without an output"
    for leftover in os.listdir(work):
        if leftover.startswith("." + stem) and "partial" in leftover:
            return stem, "a temporary file was left"
    return stem, None


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("tool")
    parser.add_argument("work")
    parser.add_argument("--cases", type=int, default=240)
    parser.add_argument("--seed", type=int, default=20261217)
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    for old in os.listdir(args.work):
        if old.startswith(("case", ".case")):
            os.remove(os.path.join(args.work, old))
    rng = random.Random(args.seed)
    copies = small_copies(args.work)
    cases = []
    for index in range(args.cases):
        name, data = copies[index % len(copies)]
        kind, mutated, broken = mutate(name, data, rng)
        cases.append((index, name, kind, mutated, broken))
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        results = list(pool.map(lambda c: run_case(args.tool, args.work, *c), cases))
    failures = [(stem, why) for stem, why in results if why]
    drawn = sum(1 for stem, why in results if not why and os.path.exists(os.path.join(args.work, stem + ".out.png")))
    print(f"{len(cases)} mutated files (seed {args.seed}): {drawn} drawn, {len(cases) - drawn - len(failures)} "
          f"refused with a message, {len(failures)} failures")
    for stem, why in failures:
        print(f"  {stem}: {why}  (the file is in {args.work})")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
