#!/usr/bin/env python3
"""Runs every spacetime-tool command line the README shows, as written, and fails when one exits
non-zero, so that the README stays true.

The commands run in README order in a scratch folder holding a copy of Setups/, and Models/ and
build/ as links to the real ones, so paths such as Setups/particle_B.xml and build/bin/... work as
the README writes them and results land in the scratch copy. The README's placeholders for a
user's own files are given real ones (PLACEHOLDERS below); a command that names a placeholder
without one here fails, so a new placeholder must be added on purpose.

Usage: readme_commands.py SOURCE_DIR BUILD_DIR
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile


def commands(readme):
    """The README's indented `build/bin/spacetime-tool ...` lines, without their comments."""
    out = []
    for line in open(readme, encoding="utf-8"):
        m = re.match(r"^    build/bin/spacetime-tool(\s.*)?$", line.rstrip("\n"))
        if m:
            args = (m.group(1) or "").split(" #")[0].strip()
            out.append(args)
    return out


def main():
    source, build = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    scratch = tempfile.mkdtemp(prefix="spacetime_readme_")
    shutil.copytree(os.path.join(source, "Setups"), os.path.join(scratch, "Setups"))
    os.symlink(os.path.join(source, "Models"), os.path.join(scratch, "Models"))
    os.symlink(build, os.path.join(scratch, "build"))
    os.makedirs(os.path.join(scratch, "other"))
    shutil.copy(os.path.join(source, "Setups", "particle_B.xml"), os.path.join(scratch, "other", "particle_B.xml"))
    # The README's stand-ins for a user's files, and what stands for them here.
    placeholders = {
        "libmine.so": os.path.join(build, "lib", "libspacetime_example_plugin.so"),
        "setup.xml": "Setups/particle_B.xml",
        "other.sto": "Setups/results/particle_B/solution.sto",
        "/tmp/out": os.path.join(scratch, "out"),
        "/tmp/panda_arm.osim": os.path.join(scratch, "panda_arm.osim"),
    }
    failures = []
    lines = commands(os.path.join(source, "README.md"))
    for args in lines:
        words = [placeholders.get(w, w) for w in args.split()]
        # A results folder the README reports on is made by solving its setup first.
        for w in words:
            m = re.match(r"^Setups/results/(\w+)$", w)
            if m and not os.path.isdir(os.path.join(scratch, w)):
                subprocess.run([os.path.join(build, "bin", "spacetime-tool"), "Setups/%s.xml" % m.group(1)],
                               cwd=scratch, capture_output=True, timeout=600)
        run = subprocess.run([os.path.join(build, "bin", "spacetime-tool")] + words, cwd=scratch,
                             capture_output=True, text=True, timeout=600)
        verdict = "ok" if run.returncode == 0 else "FAILED (exit %d)" % run.returncode
        print("spacetime-tool %s: %s" % (args, verdict), flush=True)
        if run.returncode != 0:
            failures.append(args)
            print(run.stdout[-2000:], run.stderr[-2000:], sep="\n")
    shutil.rmtree(scratch, ignore_errors=True)
    if len(lines) < 10:
        print("only %d commands found in the README: the pattern no longer matches it" % len(lines))
        return 1
    print("%d of %d README commands ran" % (len(lines) - len(failures), len(lines)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
