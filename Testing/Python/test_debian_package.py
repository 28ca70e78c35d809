"""The Debian package, installed as a user would install it: build it
(Utilities/Scripts/build-deb.sh, or take ACCENTPENCIL_DEB), `apt-get install` it, then,
from a folder outside the tree with no environment variables set, check that pvpython
and pvbatch list the filters, that /usr/bin/python3 imports accentpencil, that
accent-pencil draws a shipped photo and that its man page is there; then purge it and
check that none of its files remain.

Needs root (it installs into the system): without it, or when an accentpencil package
is already installed (the test would replace and purge it), it exits 77, which ctest
reports as skipped. Run by ctest as Package.InstallsAndPurges (label "package")."""
import os
import subprocess
import sys
import tempfile

SKIP = 77
ROOT = os.environ["ACCENTPENCIL_SOURCE_DIR"]
WORK = os.environ.get("ACCENTPENCIL_PACKAGE_WORK", tempfile.mkdtemp(prefix="accentpencil-deb-"))
CLEAN_ENV = {"PATH": "/usr/sbin:/usr/bin:/sbin:/bin", "HOME": WORK, "LANG": "C.UTF-8"}


def run(command, **kwargs):
    print("$", " ".join(command), flush=True)
    return subprocess.run(command, check=True, text=True, **kwargs)


def installed():
    status = subprocess.run(["dpkg-query", "-W", "-f=${db:Status-Abbrev}", "accentpencil"],
                            capture_output=True, text=True)
    return status.returncode == 0 and status.stdout.startswith("ii")


if os.geteuid() != 0:
    print("SKIP: installing a package needs root")
    sys.exit(SKIP)
if installed():
    print("SKIP: an accentpencil package is installed already; this test would replace it")
    sys.exit(SKIP)

deb = os.environ.get("ACCENTPENCIL_DEB")
if not deb:
    built = run([os.path.join(ROOT, "Utilities", "Scripts", "build-deb.sh"),
                 os.path.join(WORK, "build")], capture_output=True)
    print(built.stdout[-3000:])
    deb = built.stdout.strip().splitlines()[-1]
deb = os.path.abspath(deb)
print("package:", deb)
run(["lintian", "--fail-on", "error", deb])

env = dict(CLEAN_ENV, DEBIAN_FRONTEND="noninteractive")
run(["apt-get", "install", "-y", "-q", "--no-install-recommends", deb], env=env)
failures = []
files, folders = [], []
outside = tempfile.mkdtemp(prefix="outside-", dir="/tmp")
try:
    listed = [f for f in run(["dpkg-query", "-L", "accentpencil"], capture_output=True).stdout.split("\n") if f]
    files = [f for f in listed if os.path.isfile(f)]
    # The package's own folders (the shared ones, /usr/bin and the like, stay).
    folders = [f for f in listed if os.path.isdir(f) and "accentpencil" in f.lower()]
    check = lambda command: subprocess.run(command, cwd=outside, env=CLEAN_ENV,  # noqa: E731
                                           capture_output=True, text=True, timeout=600)

    lister = os.path.join(outside, "list_filters.py")
    with open(lister, "w") as f:
        f.write(
            "from paraview import servermanager as sm\n"
            "import paraview.simple\n"
            "defs = sm.ProxyManager().SMProxyManager.GetProxyDefinitionManager()\n"
            "it = defs.NewSingleGroupIterator('filters')\n"
            "it.InitTraversal()\n"
            "while not it.IsDoneWithTraversal():\n"
            "    element = defs.GetProxyDefinition('filters', it.GetProxyName())\n"
            "    print('FILTER', element.GetAttribute('label') or it.GetProxyName())\n"
            "    it.GoToNextItem()\n"
            "from paraview.modules.vtkRemotingCore import vtkPVPluginTracker\n"
            "t = vtkPVPluginTracker.GetInstance()\n"
            "for i in range(t.GetNumberOfPlugins()):\n"
            "    print('PLUGIN', t.GetPluginName(i), int(t.GetPluginLoaded(i)))\n")
    for program in ("pvpython", "pvbatch"):
        listed = check([program, lister])
        labels = [line[7:] for line in listed.stdout.splitlines() if line.startswith("FILTER ")]
        for wanted in ("Accentuated Pencil Drawing", "Line Integral Convolution"):
            if not any(wanted in label for label in labels):
                failures.append(f"{program} does not list '{wanted}' ({len(labels)} filters; "
                                f"stderr: {listed.stderr[-500:]})")
        # Loaded at start, and ParaView's own plugins still offered beside it (the
        # package's paraview.conf lists ParaView's paraview.plugins.xml first).
        plugins = dict(line.split()[1:3] for line in listed.stdout.splitlines()
                       if line.startswith("PLUGIN "))
        if plugins.get("AccentPencil") != "1":
            failures.append(f"{program} did not load the AccentPencil plugin at start: {plugins}")
        if "SurfaceLIC" not in plugins:
            failures.append(f"{program} no longer offers ParaView's own plugins: {plugins}")

    imported = check(["/usr/bin/python3", "-c",
                      "import accentpencil; print(accentpencil.vtkAccentedPencilDrawing, "
                      "accentpencil.vtkLineIntegralConvolution)"])
    if imported.returncode != 0:
        failures.append("/usr/bin/python3 cannot import accentpencil: " + imported.stderr[-500:])

    photo = "/usr/share/accentpencil/Data/Photographs/chelsea.png"
    drawing = os.path.join(outside, "chelsea_pencil.png")
    drawn = check(["accent-pencil", photo, "-o", drawing, "--quiet"])
    if drawn.returncode != 0 or not os.path.isfile(drawing):
        failures.append(f"accent-pencil did not draw {photo}: {drawn.stderr[-500:]}")
    else:
        with open(drawing, "rb") as f:
            head = f.read(24)
        width, height = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
        if head[:8] != b"\x89PNG\r\n\x1a\n" or (width, height) != (451, 300):
            failures.append(f"the drawing is not a 451 x 300 PNG: {width} x {height}")
    for needed in ("/usr/share/accentpencil/Data/Photographs/LICENSE.md",
                   "/usr/share/doc/accentpencil/copyright"):
        if needed not in files:
            failures.append(f"{needed} is not in the package")
    if check(["man", "-w", "accent-pencil"]).returncode != 0:
        failures.append("man accent-pencil finds no page")
finally:
    run(["apt-get", "purge", "-y", "-q", "accentpencil"], env=env)
left = [f for f in files + folders if os.path.lexists(f)]
if left:
    failures.append(f"{len(left)} file(s) of the package remain after the purge: {left[:5]}")
if installed():
    failures.append("the package is still installed after the purge")

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print(f"OK: installed, checked from {outside} with no environment, purged ({len(files)} files)")
