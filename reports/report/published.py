"""Published reference values, as the report shows them.

The values and their sources have one home, reference_solutions/published_values.h;
`slope-exact published` writes them to RESULTS_DIR/exact/published.json (run_comparison.sh),
and this module reads that file. What it adds is presentation only, no number: which value
belongs to which slope and what the report calls it (the tables below). Every other number in
the report comes from the results (results.py).
"""
import os

import results as R

# (key in published.json, slope: "gl" = Griffiths & Lane Example 1 or "one_crack", name in the
# report). The FOS lines of the figures and the published rows of the FOS table, in this order.
SHOWN = (
    ("griffiths_lane_ex1_fe_fos", "gl", "Griffiths & Lane FE"),
    ("griffiths_lane_ex1_bishop_fos", "gl", "Bishop & Morgenstern chart"),
    ("paper_one_crack_fos", "one_crack", "the paper (SPH)"),
)
# Published ranges: (key of the low end, key of the high end, slope, name in the report).
RANGES = (
    ("griffiths_lane_ex1_fe_band_low", "griffiths_lane_ex1_fe_band_high", "gl",
     "Griffiths & Lane FE, common meshes"),
)
# The value the G&L factors of safety are measured against (accuracy against cost, records).
GL_CHART = "griffiths_lane_ex1_bishop_fos"


class Value:
    def __init__(self, key, value, source, slope=None, method=None):
        self.key, self.value, self.source = key, float(value), source
        self.slope, self.method = slope, method or key.replace("_", " ")

    @property
    def text(self):
        return f"{self.value:g}"

    def label(self):
        return f"{self.method} {self.text}"


class Published:
    """The published values of RESULTS_DIR/exact/published.json; `missing` says why there are none."""

    def __init__(self, results):
        self.path, j = R.exact_solution(results, "published")
        self.values, self.missing = {}, None
        if j is None or j.get("case") != "published" or not isinstance(j.get("values"), dict):
            self.missing = (f"{os.path.relpath(self.path, results)} missing (run_comparison.sh writes it with "
                            "slope-exact published)")
            return
        shown = {key: (slope, method) for key, slope, method in SHOWN}
        for key, v in j["values"].items():
            slope, method = shown.get(key, (None, None))
            self.values[key] = Value(key, v["value"], v.get("source", ""), slope, method)

    def get(self, key):
        """The Value of that key, or None."""
        return self.values.get(key)

    def for_slope(self, slope):
        """The shown values of one slope, in SHOWN order."""
        return [self.values[k] for k, s, _ in SHOWN if s == slope and k in self.values]

    def ranges(self, slope):
        """[(low Value, high Value, name)] of one slope."""
        return [(self.values[lo], self.values[hi], name) for lo, hi, s, name in RANGES
                if s == slope and lo in self.values and hi in self.values]


def load(results):
    return Published(results)
