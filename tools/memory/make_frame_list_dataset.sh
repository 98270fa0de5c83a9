#!/usr/bin/env bash
# A dataset with a long frame list, for measuring what `gvins run` holds per camera frame (doc/memory.md): OUT gets
# the files of the dataset DS (symlinks: imu.txt, gnss.pos, odometer.txt, sensors.yaml) and a cam0.txt with a frame
# every 1/RATE s over DS's IMU span, every line naming the image of the last frame, named as the simulator names
# frames (imageFileName: its SOW with 9 decimals, ".png"), so that each ImageFrame's path is as long as in a
# simulated dataset (cam0.txt's rules are on the stamps: one file may be listed many times). The image is a blank
# 16 x 16 8-bit PNG.
# Run it with `gvins run --dataset OUT --out X --mode gins`: the frames are read and counted, never decoded, so the
# run costs what the IMU run costs plus the frame list. A measurement input, not a test.
#
# usage: tools/memory/make_frame_list_dataset.sh DS OUT [RATE_HZ]   (RATE_HZ default 20)
set -euo pipefail
[ $# -ge 2 ] || { sed -n '2,11p' "$0"; exit 2; }
ds="$(cd "$1" && pwd)"
out="$2"
rate="${3:-20}"
[ -f "$ds/imu.txt" ] || { echo "make_frame_list_dataset: $ds/imu.txt not found" >&2; exit 2; }
mkdir -p "$out/cam0"
for f in imu.txt gnss.pos odometer.txt sensors.yaml; do
  [ -e "$ds/$f" ] && ln -sfn "$ds/$f" "$out/$f"
done
# The IMU span in whole nanoseconds (SOW has 9 decimals in the files the simulator writes).
first=$(awk '!/^#/ && NF {print $1; exit}' "$ds/imu.txt")
last=$(tail -n 1 "$ds/imu.txt" | awk '{print $1}')
# Stamps in integer nanoseconds (exact in awk's doubles up to 2^53 ns); the week must not roll over in DS.
span='split(first, a, "."); t0 = a[1] * 1000000000 + substr(a[2] "000000000", 1, 9)
  split(last, b, "."); t1 = b[1] * 1000000000 + substr(b[2] "000000000", 1, 9)
  step = 1000000000 / rate'
name=$(awk -v first="$first" -v last="$last" -v rate="$rate" "BEGIN { $span
  t = t0 + int((t1 - t0) / step) * step; printf \"%d.%09d.png\", int(t / 1000000000), t % 1000000000 }")
python3 - "$out/cam0/$name" <<'EOF'
import struct, sys, zlib
# A 16 x 16 8-bit grayscale PNG (signature, IHDR, IDAT, IEND; PNG specification, ISO/IEC 15948).
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
rows = b"".join(b"\x00" + bytes(16) for _ in range(16))
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 16, 16, 8, 0, 0, 0, 0)) + \
      chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b"")
open(sys.argv[1], "wb").write(png)
EOF
awk -v first="$first" -v last="$last" -v rate="$rate" -v name="$name" "BEGIN { $span
  print \"# cam0.txt: camera time (exposed at IMU time SOW + td), image file in cam0/\"
  print \"# SOW(s) image\"
  for (t = t0; t <= t1; t += step) printf \"%d.%09d %s\\n\", int(t / 1000000000), t % 1000000000, name
}" > "$out/cam0.txt"
echo "$(($(wc -l < "$out/cam0.txt") - 2)) frames at $rate Hz over SOW $first to $last -> $out"
