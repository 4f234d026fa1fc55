#!/usr/bin/env python3
"""Runs every code block the README shows, so that the README stays true:

- an ```xml block that is a whole setup is solved as written (from a copy of Setups/, where its
  relative paths lead); a study is read and its variants checked (`study --list`, from
  Setups/studies/); one that is a setup's element (<verifier>, <mesh_refinement>) or a
  component (<IpoptSolver>) is put into a shipped setup in place of its own, and that setup must
  read and build (check-derivatives builds the problem without solving);
- a ```python block runs with the build's module (`import spacetime` put first if it has none),
  from the scratch folder as the README's "run from the repository's root" means;
- a ```cpp block compiles (syntax only) after the core's headers it names.

Usage: readme_blocks.py SOURCE_DIR BUILD_DIR CXX
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET


def blocks(readme):
    """(language, text, line) of each fenced block."""
    out, language, text, start = [], None, [], 0
    for number, line in enumerate(open(readme, encoding="utf-8"), 1):
        fence = re.match(r"^```(\w*)\s*$", line)
        if fence and language is None:
            language, text, start = fence.group(1), [], number
        elif fence:
            out.append((language, "".join(text), start))
            language = None
        elif language is not None:
            text.append(line)
    return out


# The shipped setup each kind of fragment is tried in, and the element of it the fragment replaces.
FRAGMENT_HOSTS = {
    "verifier": ("pendulum_swingup", None),
    "mesh_refinement": ("pendulum_swingup", None),
    "IpoptSolver": ("pendulum_swingup", "solver"),
}


def xml_case(text, scratch, tool, index):
    root = ET.fromstring(text)
    if root.tag == "SpacetimeStudy":  # read and every variant checked against its setup, none run
        path = os.path.join(scratch, "Setups", "studies", "readme_block_%d.xml" % index)
        open(path, "w").write(text)
        return [tool, "study", path, "--list"]
    if root.tag == "SpacetimeTool":
        path = os.path.join(scratch, "Setups", "readme_block_%d.xml" % index)
        open(path, "w").write(text)
        return [tool, "--results-dir", os.path.join(scratch, "out%d" % index), path]
    if root.tag not in FRAGMENT_HOSTS:
        raise KeyError("no shipped setup to try a <%s> block in: add it to FRAGMENT_HOSTS" % root.tag)
    host, wrapper = FRAGMENT_HOSTS[root.tag]
    setup = open(os.path.join(scratch, "Setups", host + ".xml")).read()
    element = "<%s>%s</%s>" % (wrapper, text, wrapper) if wrapper else text
    tag = wrapper or root.tag
    if re.search(r"<%s>.*?</%s>" % (tag, tag), setup, re.S):
        setup = re.sub(r"<%s>.*?</%s>" % (tag, tag), lambda _: element, setup, count=1, flags=re.S)
    else:
        setup = setup.replace("</SpacetimeTool>", element + "\n</SpacetimeTool>")
    path = os.path.join(scratch, "Setups", "readme_block_%d.xml" % index)
    open(path, "w").write(setup)
    return [tool, "check-derivatives", path]


def cpp_case(text, source, scratch, cxx, index):
    includes = "#include \"Core/Problem/Constraint.h\"\n#include \"Core/Problem/Objective.h\"\nusing namespace spacetime;\n"
    path = os.path.join(scratch, "readme_block_%d.cpp" % index)
    open(path, "w").write(includes + text)
    return [cxx, "-std=c++17", "-fsyntax-only", "-I", source, "-I", "/usr/include/eigen3", path]


def main():
    source, build, cxx = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]), sys.argv[3]
    tool = os.path.join(build, "bin", "spacetime-tool")
    scratch = tempfile.mkdtemp(prefix="spacetime_readme_blocks_")
    shutil.copytree(os.path.join(source, "Setups"), os.path.join(scratch, "Setups"),
                    ignore=shutil.ignore_patterns("results"))
    os.symlink(os.path.join(source, "Models"), os.path.join(scratch, "Models"))
    environment = dict(os.environ, PYTHONPATH=os.path.join(build, "python"), PYTHONDONTWRITEBYTECODE="1")
    found, failures = blocks(os.path.join(source, "README.md")), []
    for index, (language, text, line) in enumerate(found):
        if language == "xml":
            command = xml_case(text, scratch, tool, index)
        elif language == "python":
            script = os.path.join(scratch, "readme_block_%d.py" % index)
            prefix = "" if re.search(r"^import spacetime", text, re.M) else "import spacetime\n"
            open(script, "w").write(prefix + text)
            command = ["/usr/bin/python3", script]
        elif language == "cpp":
            command = cpp_case(text, source, scratch, cxx, index)
        else:
            print("README.md:%d: a ```%s block: no way to run it here" % (line, language))
            failures.append(line)
            continue
        run = subprocess.run(command, cwd=scratch, capture_output=True, text=True, timeout=600, env=environment)
        verdict = "ok" if run.returncode == 0 else "FAILED (exit %d)" % run.returncode
        print("README.md:%d: ```%s block: %s" % (line, language, verdict), flush=True)
        if run.returncode != 0:
            failures.append(line)
            print(run.stdout[-2000:], run.stderr[-2000:], sep="\n")
    shutil.rmtree(scratch, ignore_errors=True)
    if len(found) < 5:
        print("only %d blocks found in the README: the pattern no longer matches it" % len(found))
        return 1
    print("%d of %d README blocks ran" % (len(found) - len(failures), len(found)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
