#!/usr/bin/env bash
# Renders OUT_DIR/index.html headless with Debian's chromium, as a reader would see it, and
# checks that the screenshot is not blank: enough non-white pixels (text and figures), enough
# coloured ones and enough distinct colours (the figures' images loaded, not only text).
#
#   reports/check_report.sh OUT_DIR [--height PX]
#
# Writes OUT_DIR/screenshot.png (1400 px wide, 4000 px high by default: the top of the page).
# Exit status: 0 ok, 1 blank or failed render, 77 chromium not installed (ctest: skipped).
set -euo pipefail
out=${1:?usage: reports/check_report.sh OUT_DIR [--height PX]}
height=4000
[ "${2:-}" = "--height" ] && height=${3:?}
out=$(cd "$out" && pwd)
[ -f "$out/index.html" ] || { echo "check_report: $out/index.html missing" >&2; exit 1; }
browser=""
for b in chromium chromium-browser; do
  command -v "$b" > /dev/null 2>&1 && { browser=$b; break; }
done
[ -n "$browser" ] || { echo "check_report: chromium not installed (scripts/install-deps.sh installs it)" >&2; exit 77; }
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
shot="$out/screenshot.png"
rm -f "$shot"
timeout 180 "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$profile" --hide-scrollbars --screenshot="$shot" \
  --window-size=1400,"$height" "file://$out/index.html" > "$profile/chromium.log" 2>&1 || true
[ -s "$shot" ] || { echo "check_report: chromium wrote no screenshot" >&2; tail -20 "$profile/chromium.log" >&2; exit 1; }
/usr/bin/python3 - "$shot" <<'EOF'
import sys
import matplotlib.image as mpimg
import numpy as np
img = mpimg.imread(sys.argv[1])[..., :3].astype(float)
if img.max() > 1.0:
    img /= 255.0
h, w, _ = img.shape
nonwhite = float((img.min(axis=2) < 0.9).mean())
sat = (img.max(axis=2) - img.min(axis=2)) > 0.25
coloured = float(sat.mean())
# Colours in use among the saturated pixels (8 levels per channel, bins of >= 50 pixels):
# text and a red "not available" note give a handful, plotted figures (colour maps) over 100.
q = (np.clip(img, 0, 0.999) * 8).astype(int)
codes = (q[..., 0] * 64 + q[..., 1] * 8 + q[..., 2])[sat]
hues = int((np.bincount(codes.ravel(), minlength=512) >= 50).sum())
print(f"check_report: screenshot {w} x {h} px, {100 * nonwhite:.1f} % non-white, "
      f"{100 * coloured:.2f} % coloured, {hues} colours")
ok = nonwhite >= 0.03 and coloured >= 0.005 and hues >= 40
if not ok:
    print("check_report: FAIL: the rendered page looks blank, or its figures did not load "
          "(needs >= 3 % non-white, >= 0.5 % coloured pixels, >= 40 colours)", file=sys.stderr)
sys.exit(0 if ok else 1)
EOF
echo "check_report: ok: $shot"
