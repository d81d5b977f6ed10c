"""ISO 2631-1 Wk weighting and ISO 8608 random roads (issue 5, "Must show")."""

import math

import numpy as np
import pytest
from scipy.signal import welch

from motionsim.core.errors import InputError
from motionsim.models.suspension.ride import comfort, weighted_rms, wk_filter, wk_response
from motionsim.models.suspension.roads import ISO_BAND, ISO_DX, iso_psd, make_road

# ISO 2631-1:1997 Table 3, Wk (principal weighting, z axis, seated), factors x 1000 at the
# one-third-octave centres 1, 4, 8 and 16 Hz: 482, 967, 1036, 768 (the values as transcribed
# identically in several public ride-comfort codes; the same numbers follow from the
# standard's Annex A transfer function, which test_wk_formula_matches_table checks too).
WK_TABLE = {1.0: 0.482, 4.0: 0.967, 8.0: 1.036, 16.0: 0.768}


@pytest.mark.parametrize("f", sorted(WK_TABLE))
def test_wk_filter_gain_matches_standard(f):
    """The weighting applied to a simulated record (200 samples/s, as the runs) passes a sine at the table's gain within 2 %."""
    fs = 200.0
    t = np.arange(0, 20.0, 1 / fs)
    x = np.sin(2 * math.pi * f * t)
    y = wk_filter(x, fs)
    mid = slice(int(2 * fs), int(18 * fs))  # away from the record's ends
    gain = np.sqrt(np.mean(y[mid] ** 2)) / np.sqrt(np.mean(x[mid] ** 2))
    assert gain == pytest.approx(WK_TABLE[f], rel=0.02)


def test_wk_formula_matches_table():
    for f, w in WK_TABLE.items():
        assert abs(wk_response(f)) == pytest.approx(w, rel=0.005)
    assert abs(wk_response(0.0)) == 0.0


def test_weighted_rms_of_a_sine_and_comfort_bands():
    fs = 200.0
    t = np.arange(0, 30.0, 1 / fs)
    a = 1.0 * np.sin(2 * math.pi * 4.0 * t)  # 1 m/s^2 amplitude at 4 Hz: rms 0.707, weighted 0.684
    assert weighted_rms(a, fs) == pytest.approx(0.967 / math.sqrt(2), rel=0.02)
    assert comfort(0.2) == "not uncomfortable"
    assert comfort(0.55) == "a little uncomfortable / fairly uncomfortable"
    assert comfort(3.0) == "extremely uncomfortable"


@pytest.mark.parametrize("cls,seed", [("C", 1), ("A", 7), ("F", 3)])
def test_iso8608_road_spectrum_within_3_db(cls, seed):
    """The generated road's Welch spectrum lies within 3 dB of Gd(n) over the band."""
    road = make_road(f"iso-{cls}", length=20000.0, seed=seed)
    h = road.table.column("height_m")
    n, g = welch(h, fs=1 / ISO_DX, nperseg=4096)  # about 100 averaged segments, 0.0024 cycle/m bins
    # bins whose whole Hann main lobe (4 bins) lies inside the standard's band 0.011-2.83 cycle/m
    dn = n[1] - n[0]
    band = (n >= ISO_BAND[0] + 2 * dn) & (n <= ISO_BAND[1] - 2 * dn)
    assert band.sum() > 1000 and n[band][0] < 0.02 and n[band][-1] > 2.8
    err_db = 10 * np.log10(g[band] / iso_psd(n[band], cls))
    assert np.max(np.abs(err_db)) < 3.0


def test_iso_roads_seeded_and_classes_scale():
    a = make_road("iso-C", length=500, seed=2).table.column("height_m")
    b = make_road("iso-C", length=500, seed=2).table.column("height_m")
    c = make_road("iso-C", length=500, seed=3).table.column("height_m")
    d = make_road("iso-D", length=500, seed=2).table.column("height_m")
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert np.std(d) / np.std(a) == pytest.approx(2.0, rel=1e-9)  # Gd(n0) x 4 -> heights x 2


def test_named_roads_and_errors(tmp_path):
    bump = make_road("bump:height=0.05,length=1,at=10")
    assert bump.table(10.5) == pytest.approx(0.05) and bump.table(9.0) == 0.0 and bump.features_end_m == 11.0
    assert make_road("pothole").table(10.25) == pytest.approx(-0.05)
    assert make_road("step").table(30.0) == pytest.approx(0.05)
    assert make_road("seed").features_end_m == 51.0
    with pytest.raises(InputError) as e:
        make_road("no-such-road")
    assert "road" in str(e.value) and "iso-A" in str(e.value)
    with pytest.raises(InputError):
        make_road("bump:height=x")
    bad = tmp_path / "bad.csv"
    bad.write_text("x_m,height_m\n0,0\n5,zz\n")
    with pytest.raises(InputError) as e:
        make_road(str(bad))
    assert "line 3" in str(e.value)
