# SPDX-License-Identifier: BSD-3-Clause
"""Peak memory of one vtkLineIntegralConvolution update on an N x N vortex (Linux).

    PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 \\
        Benchmarks/lic_peak_memory.py [N ...]

Builds the field first, then resets the kernel's peak-RSS mark (VmHWM, through
/proc/self/clear_refs) and reports how far one streamline-reuse LIC raises it above the
resident size before the update: the filter's own buffers and its output. Meaningful
for large images, whose buffers glibc maps fresh from the kernel (blocks above its mmap
threshold, at most 32 MB); small ones reuse memory the process already holds.
"""
import gc
import sys
import time

from accentpencil import vtkLineIntegralConvolution

from compare_rlic import vortex_image  # the same vortex as the rlic comparison


def status_mb(key):
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith(key):
                return int(line.split()[1]) / 1024
    raise KeyError(key)


def main():
    for n in [int(a) for a in sys.argv[1:]] or [4096]:
        image = vortex_image(n, n)[2]
        gc.collect()
        before = status_mb("VmRSS")
        with open("/proc/self/clear_refs", "w") as clear:
            clear.write("5")  # resets VmHWM
        lic = vtkLineIntegralConvolution()
        lic.SetInputData(image)
        lic.SetAlgorithm(1)
        start = time.perf_counter()
        lic.Update()
        seconds = time.perf_counter() - start
        print(f"{n} x {n}: resident {before:.0f} MB before the update, peak +"
              f"{status_mb('VmHWM') - before:.0f} MB during it "
              f"(output {4 * n * n / 2**20:.0f} MB), {seconds * 1e3:.0f} ms")
        del lic, image


if __name__ == "__main__":
    main()
