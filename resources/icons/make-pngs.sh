#!/usr/bin/env bash
# Renders the PNG sizes of the icon from harley-studio.svg (rsvg-convert, Debian package librsvg2-bin). The
# PNGs are committed, so the build needs neither this script nor the tool; run it after changing the SVG.
set -euo pipefail
cd "$(dirname "$0")"
for size in 16 22 24 32 48 64 128 256; do
  rsvg-convert -w "$size" -h "$size" harley-studio.svg -o "harley-studio-$size.png"
done
