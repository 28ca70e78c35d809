#!/usr/bin/python3
"""accent-pencil's memory budget: a hostile header is refused before decoding, with the
estimate and the ways out; --max-size reduces on reading; --max-pixels decides.

    test_command_line_budget.py ACCENT_PENCIL WORK_DIR
"""
import os
import resource
import struct
import subprocess
import sys
import unittest
import zlib

SOURCE = os.environ.get("ACCENTPENCIL_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
TOOL, WORK = sys.argv[1], sys.argv[2]


def huge_png(path, width=60000, height=50000):
    """177 bytes whose header claims width x height pixels (a valid IHDR checksum)."""
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    chunk = b"IHDR" + header
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + struct.pack(">I", 13) + chunk
                + struct.pack(">I", zlib.crc32(chunk) & 0xFFFFFFFF) + bytes(100))


def run(*args, address_space=None):
    def limit():
        # AddressSanitizer reserves terabytes of address space: no limit under it.
        if address_space and os.environ.get("ACCENTPENCIL_SANITIZED") != "1":
            resource.setrlimit(resource.RLIMIT_AS, (address_space, address_space))
    return subprocess.run([TOOL, *args, "--quiet"], capture_output=True, text=True, timeout=120,
                          preexec_fn=limit)


class MemoryBudget(unittest.TestCase):
    def setUp(self):
        os.makedirs(WORK, exist_ok=True)
        self.output = os.path.join(WORK, "out.png")
        if os.path.exists(self.output):
            os.remove(self.output)

    def test_a_huge_header_is_refused_before_decoding_with_the_ways_out(self):
        photo = os.path.join(WORK, "huge.png")
        huge_png(photo)
        # Under 2 GB of address space: decoding 9 GB, or drawing 360, would fail or be killed.
        done = run(photo, "-o", self.output, address_space=2 << 30)
        self.assertEqual(done.returncode, 1, done.stderr)
        self.assertIn("60000 x 50000 pixels (3000.0 megapixels), more than the", done.stderr)
        self.assertIn("Drawing it takes about 360.1 GB", done.stderr)
        self.assertIn("--max-size", done.stderr)
        self.assertIn("--max-pixels 3000000000", done.stderr)
        self.assertFalse(os.path.exists(self.output))

    def test_max_size_reduces_on_reading(self):
        done = run(os.path.join(SOURCE, "Data", "Photographs", "boats.jpg"), "-o", self.output, "--max-size", "300")
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(self.output, "rb") as f:
            self.assertEqual(struct.unpack(">II", f.read(24)[16:24]), (300, 188))

    def test_max_pixels_is_the_users_limit(self):
        boats = os.path.join(SOURCE, "Data", "Photographs", "boats.jpg")
        done = run(boats, "-o", self.output, "--max-pixels", "10000")
        self.assertEqual(done.returncode, 1, done.stderr)
        self.assertIn("960 x 600 pixels (576000 pixels), more than the 10000 pixels allowed", done.stderr)
        self.assertIn("--max-size 123", done.stderr)
        self.assertFalse(os.path.exists(self.output))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
