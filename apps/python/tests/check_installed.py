"""python.install: the module installed under PREFIX/MODULE_DIR is found there and runs.

MODULE_DIR is the interpreter's platlib relative to its scheme's data prefix, so an
install with that prefix puts the module in the platlib directory Python searches;
the import from PREFIX/MODULE_DIR is the installed module, and its margins of the
installed example equal the installed CLI's report.
"""
import json
import os
import subprocess
import sys
import sysconfig

prefix, module_dir = sys.argv[1], sys.argv[2]
assert os.path.join(sysconfig.get_path("data"), module_dir) == sysconfig.get_path("platlib"), module_dir
sys.path.insert(0, os.path.join(prefix, module_dir))
import rgeso  # noqa: E402

assert os.path.realpath(rgeso.__file__).startswith(os.path.realpath(prefix) + os.sep), rgeso.__file__
example = os.path.join(prefix, "share", "rgeso-tune", "examples", "vcm_paper.json")
r = subprocess.run([os.path.join(prefix, "bin", "rgeso-tune"), "margins", example, "--json", "-o",
                    os.path.join(os.path.dirname(prefix), "out")], capture_output=True, text=True)
assert r.returncode in (0, 1), r.stderr
expected = json.loads(r.stdout)["margins"]
actual = rgeso.margins(example)["margins"]
for key in ("gain_margin_db", "phase_margin_deg", "delay_margin_s", "modulus_margin"):
    assert actual[key] == expected[key], (key, actual[key], expected[key])
print(f"rgeso {rgeso.__version__} imported from {rgeso.__file__}: margins as the installed CLI's")
