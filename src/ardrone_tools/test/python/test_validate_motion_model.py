"""validate_motion_model writes the figures' JSON, the Figure 9 trace and three plots."""
import json
import os
import subprocess

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "validate_motion_model")


def test_writes_json_csv_and_plots(tmp_path):
    proc = subprocess.run(["/usr/bin/python3", SCRIPT, "--out", str(tmp_path), "--hover-runs", "2"],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout[-3000:]
    assert "Table 1" in proc.stdout and "Hover" in proc.stdout
    with open(str(tmp_path / "motion_validation.json")) as fh:
        figures = json.load(fh)
    assert figures["hover_runs"] == 2
    for s in ("005", "010", "015", "020", "025"):
        v, eq18 = figures["table1_s%s_v_mps" % s], figures["table1_s%s_v_eq18_mps" % s]
        assert abs(v - eq18) <= 0.05 * eq18, (s, v, eq18)
        assert figures["units"]["table1_s%s_v_mps" % s] == "m/s"
    for name in ("fig9_velocity.csv", "table1.png", "fig9_velocity.png", "hover.png"):
        assert (tmp_path / name).stat().st_size > 1000, name


def test_refuses_bad_arguments(tmp_path):
    proc = subprocess.run(["/usr/bin/python3", SCRIPT, "--out", str(tmp_path), "--hover-runs", "0"],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60)
    assert proc.returncode != 0
    assert "--hover-runs must be >= 1" in proc.stdout
