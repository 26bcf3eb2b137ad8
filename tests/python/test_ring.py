"""Ring cases, area matrices and positions from Python against the command line's JSON."""
import threading
import time

import numpy as np
import pytest

import ringtwist
from conftest import read_json, run_cli

TOP_RING_KEYWORDS = dict(
    name="top ring, barrel face", radial_width_mm=3.7, height_mm=1.50, end_gap_mm=0.20,
    face_shape="barrel", barrel_drop_mm=0.008, barrel_apex_height_mm=0.75,
    youngs_modulus_GPa=160, poisson_ratio=0.28, density_kg_m3=7200, tangential_force_N=13.0,
    bore_diameter_mm=90.2, groove_height_mm=1.53, groove_root_diameter_mm=82.2,
    upper_flank_tilt_deg=0.0, lower_flank_tilt_deg=0.0, sections=181, gap_grading=3.0,
    tie="exact", installation_bending=True, rolling_contact=False)


@pytest.fixture(scope="module")
def top(cases):
    return ringtwist.RingCase.load(str(cases / "top_ring_barrel.toml"))


@pytest.fixture(scope="module")
def second(cases):
    return ringtwist.RingCase.load(str(cases / "second_ring_taper_bevel.toml"))


def test_case_properties_are_si(top):
    assert top.name == "top ring, barrel face"
    assert top.bore_diameter_m == pytest.approx(90.2e-3, rel=1e-15)
    assert top.height_m == pytest.approx(1.5e-3, rel=1e-15)
    assert top.youngs_modulus_Pa == pytest.approx(160e9, rel=1e-15)
    assert top.side_clearance_m == pytest.approx(0.03e-3, rel=1e-9)
    f, m = top.axial_force_grid_N, top.twisting_moment_grid_Nm
    assert f.shape == (41,) and m.shape == (41,) and f.dtype == np.float64
    p = top.section_properties()
    # Barrel face: a little less than the bounding rectangle.
    assert 0.99 * 3.7e-3 * 1.5e-3 < p["area_m2"] < 3.7e-3 * 1.5e-3
    assert p["centroid_z_m"] == pytest.approx(0.75e-3, rel=1e-9)  # symmetric section
    assert abs(p["I_rz_m4"]) < 1e-6 * p["I_rr_m4"]
    assert p["J_m4"] > 0 and p["shear_area_m2"] < p["area_m2"]
    assert p["mass_per_length_kg_per_m"] == pytest.approx(7200 * p["area_m2"], rel=1e-12)
    assert p["polygon_r_m"].shape == p["polygon_z_m"].shape


def test_keywords_build_the_same_case(top):
    k = ringtwist.RingCase(**TOP_RING_KEYWORDS,
                           axial_force_N=list(top.axial_force_grid_N),
                           twisting_moment_Nm=top.twisting_moment_grid_Nm)
    assert k.section_properties()["J_m4"] == top.section_properties()["J_m4"]
    a, b = ringtwist.position(k, 66.85, 0.1495), ringtwist.position(top, 66.85, 0.1495)
    for key in ("twist_rad", "centroid_dz_m", "gap_outer_top_m"):
        assert np.array_equal(a[key], b[key])


def test_bad_keyword_raises_input_error_naming_field():
    kw = dict(TOP_RING_KEYWORDS, groove_height_mm=1.4)  # ring higher than its groove
    with pytest.raises(ringtwist.InputError) as e:
        ringtwist.RingCase(**kw)
    assert isinstance(e.value, ValueError)
    assert "groove.height_mm" in str(e.value) and "(keyword groove_height_mm)" in str(e.value)
    with pytest.raises(TypeError, match="unknown keyword 'groove_hieght_mm'"):
        ringtwist.RingCase(**dict(TOP_RING_KEYWORDS, groove_hieght_mm=1.6))
    with pytest.raises(ringtwist.InputError, match="material.youngs_modulus_GPa"):
        ringtwist.RingCase(**{k: v for k, v in TOP_RING_KEYWORDS.items()
                              if k != "youngs_modulus_GPa"})


def test_bad_case_file_message_equals_the_cli(cases, tmp_path):
    text = (cases / "top_ring_barrel.toml").read_text().replace("height_mm = 1.53",
                                                                "height_mm = 1.45")
    bad = tmp_path / "bad.toml"
    bad.write_text(text)
    with pytest.raises(ringtwist.InputError) as e:
        ringtwist.RingCase.load(str(bad))
    assert "groove.height_mm" in str(e.value)
    r = run_cli("areas", bad, "--out", tmp_path / "out", check=False)
    assert r.returncode != 0
    assert str(e.value) in r.stderr
    with pytest.raises(ringtwist.InputError, match="no such file"):
        ringtwist.RingCase.load(str(tmp_path / "missing.toml"))


def test_invalid_property_raises_on_solve(top):
    c = top.copy()
    c.groove_height_m = 1.0e-3
    with pytest.raises(ringtwist.InputError, match="groove.height_mm"):
        c.validate()
    with pytest.raises(ringtwist.InputError):
        ringtwist.position(c, 0.0, 0.0)
    assert top.groove_height_m == pytest.approx(1.53e-3)  # the copy only


def test_areas_equal_the_cli_bit_for_bit(cases, tmp_path):
    case_file = cases / "second_ring_taper_bevel.toml"
    run_cli("areas", case_file, "--out", tmp_path, "--threads", "2")
    j = read_json(tmp_path / "areas.json")
    a = ringtwist.areas(ringtwist.RingCase.load(str(case_file)), threads=1)
    n, m = len(j["axial_force_N"]), len(j["twisting_moment_Nm"])
    for key in ("area_above_m2", "area_below_m2"):
        assert a[key].shape == (n, m) and a[key].dtype == np.float64
        assert np.array_equal(a[key], np.array(j[key]))
    assert a["floating"].dtype == np.bool_
    assert np.array_equal(a["floating"], np.array(j["floating"], dtype=bool))
    assert np.array_equal(a["axial_force_N"], j["axial_force_N"])
    for key in ("side_clearance_m", "throat_circumference_m", "static_twist_mean_rad",
                "static_twist_free_mean_rad"):
        assert a[key] == j[key]
    for key in ("static_twist_theta_rad", "static_twist_rad", "static_twist_free_rad"):
        assert np.array_equal(a[key], j[key]), key


def test_areas_on_a_given_grid(top):
    f = np.linspace(-100.0, 100.0, 5)
    a = ringtwist.areas(top, forces_N=f, moments_Nm=[-0.1, 0.0, 0.1], threads=2)
    assert a["area_above_m2"].shape == (5, 3) and a["floating"].shape == (5, 3)
    assert np.array_equal(a["axial_force_N"], f)
    # Pushed up hard: seated on the upper flank (nothing above), open below.
    assert a["area_above_m2"][-1, 1] < 1e-3 * a["area_below_m2"][-1, 1]
    with pytest.raises(ringtwist.InputError):
        ringtwist.areas(top, forces_N=[1.0])  # a grid needs >= 2 points


def test_position_equals_the_cli(cases, tmp_path):
    case_file = cases / "top_ring_barrel.toml"
    run_cli("position", case_file, "--force", "66.85", "--moment", "0.1495", "--json",
            tmp_path / "p.json")
    j = read_json(tmp_path / "p.json")
    p = ringtwist.position(ringtwist.RingCase.load(str(case_file)), 66.85, 0.1495)
    sections = j["sections"]
    assert p["theta_rad"].shape == (len(sections),) and p["twist_rad"].dtype == np.float64
    for key in ("theta_rad", "twist_rad", "centroid_dr_m", "centroid_dz_m", "gap_outer_top_m",
                "gap_inner_top_m", "gap_outer_bottom_m", "gap_inner_bottom_m"):
        assert np.array_equal(p[key], [s[key] for s in sections]), key
    for key in ("area_above_m2", "area_below_m2", "floating"):
        assert p[key] == j[key], key
    # Flags per section (the face touching the bore) are numpy bool arrays.
    assert p["liner_contact"].dtype == np.bool_
    assert np.array_equal(p["liner_contact"], [s["liner_contact"] for s in sections])


def test_tension_sweep_static_twist_is_monotonic(second):
    twists = []
    for t in np.linspace(6.0, 18.0, 5):
        c = second.copy()
        c.tangential_force_N = float(t)
        twists.append(ringtwist.inserted(c)["static_twist_mean_rad"])
    assert all(b > a for a, b in zip(twists, twists[1:])) or \
        all(b < a for a, b in zip(twists, twists[1:]))
    assert twists[0] != 0.0
    # The same number the area sweep reports.
    grid = ringtwist.areas(second, forces_N=[0.0, 1.0], moments_Nm=[0.0, 0.01])
    assert grid["static_twist_mean_rad"] == ringtwist.inserted(second)["static_twist_mean_rad"]
    assert grid["static_twist_free_mean_rad"] == \
        ringtwist.inserted(second)["static_twist_free_mean_rad"]


def test_seated_is_the_headline_static_twist(second):
    s = ringtwist.seated(second)
    free = ringtwist.inserted(second)
    assert s["mean_twist_rad"] == s["static_twist_mean_rad"]
    assert free["mean_twist_rad"] == free["static_twist_free_mean_rad"]
    # Seated on the lower flank: every section's lowest corner touches.
    assert min(np.minimum(s["gap_outer_bottom_m"], s["gap_inner_bottom_m"])) <= 0.0
    assert s["static_twist_mean_rad"] != s["static_twist_free_mean_rad"]


def test_solves_release_the_gil(second):
    """While one thread solves, Python code runs in another; two solves run at once."""
    f = np.linspace(-50.0, 50.0, 9)
    m = np.linspace(-0.2, 0.2, 9)
    reference = ringtwist.areas(second, forces_N=f, moments_Nm=m, threads=1)
    started, done = threading.Event(), threading.Event()
    ticks = 0

    def solve():
        started.set()
        ringtwist.areas(second, forces_N=f, moments_Nm=m, threads=1)
        done.set()

    t = threading.Thread(target=solve)
    t.start()
    started.wait()
    while not done.is_set():
        ticks += 1
    t.join()
    # With the GIL held through the solve, this loop could not run until it ended.
    assert ticks > 1000, ticks

    results, spans = [None, None], [None, None]

    def worker(k):
        t0 = time.perf_counter()
        results[k] = ringtwist.areas(second, forces_N=f, moments_Nm=m, threads=1)
        spans[k] = (t0, time.perf_counter())

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(2)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for r in results:
        assert np.array_equal(r["area_above_m2"], reference["area_above_m2"])
        assert np.array_equal(r["area_below_m2"], reference["area_below_m2"])
    assert max(s[0] for s in spans) < min(s[1] for s in spans)  # they overlapped


def test_readme_example_runs(cases, tmp_path):
    """The README's Python example, as printed (cases/ relative to the checkout)."""
    import re
    import subprocess
    import sys
    readme = (cases.parent / "README.md").read_text()
    code = re.search(r"```python\n(.*?)```", readme, re.S).group(1)
    import os
    from pathlib import Path
    env = dict(os.environ, PYTHONPATH=str(Path(ringtwist.__file__).resolve().parents[1]))
    r = subprocess.run([sys.executable, "-c", code.replace('"cases/', f'"{cases}/')],
                       cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    table = np.array([line.strip(" []").split() for line in r.stdout.strip().split("\n")],
                     dtype=float)
    assert table.shape == (5, 2)
    assert (np.diff(table[:, 1]) != 0).all()
