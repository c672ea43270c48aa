# Reads one ASCII VTK PolyData file that demsph writes (reference/io/vtk.cpp) and prints what the slurry
# picture (slurry_picture.gp) plots, lengths in µm, in the x–y plane (the side view along −z):
#
#   awk -v mode=fluid -f vtp_side_view.awk fluid_NNNNNN.vtp
#       one line per particle: x [µm], y [µm], v_x [m/s]
#   awk -v mode=bodies -v ylo=Y0 -v yhi=Y1 -v out=PREFIX -f vtp_side_view.awk bodies_NNNNNN.vtp
#       PREFIX.grains: every face of every grain whose outward normal faces the viewer (n_z > 0), as a closed
#           polygon (its points, the first repeated) followed by a blank line; drawn at x, x − Lx and x + Lx
#           when it reaches across the periodic boundary (the data are clipped to [x0, x0 + Lx] by the plot);
#       PREFIX.plates: the same of the plates' tiles in the front layer (the largest z; the layers behind it
#           project onto the same squares);
#       PREFIX.info: key=value lines: x0, Lx (the workpiece's x extent [µm]), ybot, ytop (the plates' lowest and
#           highest y [µm]), s (the upper plate's lowest y [µm]: the gap, the workpiece's face being at y = 0),
#           tile (a tile's x extent [µm]: the fluid spacing of a generated slurry), grains, tiles (counts),
#           V (the x velocity of the highest plate [m/s]), time [s].
#     A body is a plate tile when every one of its vertices is at y <= ylo or at y >= yhi [µm] (give the fluid's
#     y range: the plates are outside it, every grain reaches into it).
# Also (both modes) mode=time prints the file's TimeValue [s].
# Fails (exit 1) when an array the mode needs is missing.

/<DataArray/ {
  name = $0
  sub(/.*Name="/, "", name)
  sub(/".*/, "", name)
  n[name] = 0
  reading = 1
  next
}
/<\/DataArray>/ { reading = 0; next }
reading {
  for (i = 1; i <= NF; i++) a[name, n[name]++] = $i
}

function need(key) {
  if (!(key in n)) { print "vtp_side_view.awk: " FILENAME ": no DataArray " key > "/dev/stderr"; exit 1 }
}

function emit(file, f, shift,   j, p, first) {
  for (j = off0[f]; j < off1[f]; j++) {
    p = a["connectivity", j]
    printf "%.6g %.6g\n", a["position", 3 * p] * 1e6 + shift, a["position", 3 * p + 1] * 1e6 > file
  }
  p = a["connectivity", off0[f]]
  printf "%.6g %.6g\n\n", a["position", 3 * p] * 1e6 + shift, a["position", 3 * p + 1] * 1e6 > file
}

END {
  need("TimeValue")
  if (mode == "time") { print a["TimeValue", 0]; exit 0 }
  need("position")
  if (mode == "fluid") {
    need("velocity")
    for (i = 0; i < n["position"] / 3; i++)
      printf "%.6g %.6g %.6g\n", a["position", 3 * i] * 1e6, a["position", 3 * i + 1] * 1e6, a["velocity", 3 * i]
    exit 0
  }
  need("velocity"); need("body_id"); need("connectivity"); need("offsets")
  faces = n["offsets"]
  # Per body: its y extent and x extent [µm]; per face: its index range in connectivity.
  for (f = 0; f < faces; f++) {
    off0[f] = f == 0 ? 0 : a["offsets", f - 1]
    off1[f] = a["offsets", f]
    b = a["body_id", f]
    for (j = off0[f]; j < off1[f]; j++) {
      p = a["connectivity", j]
      x = a["position", 3 * p] * 1e6
      y = a["position", 3 * p + 1] * 1e6
      if (!(b in ymin) || y < ymin[b]) ymin[b] = y
      if (!(b in ymax) || y > ymax[b]) ymax[b] = y
      if (!(b in xmin) || x < xmin[b]) xmin[b] = x
      if (!(b in xmax) || x > xmax[b]) xmax[b] = x
      z = a["position", 3 * p + 2] * 1e6
      if (!(b in zmax) || z > zmax[b]) zmax[b] = z
    }
  }
  x0 = ""; x1 = ""; zfront = ""; ybot = ""; ytop = ""; gap = ""; tiles = 0; grains = 0
  for (b in ymin) {
    plate[b] = ymax[b] <= ylo + 0 || ymin[b] >= yhi + 0
    if (plate[b]) {
      tiles++
      if (zfront == "" || zmax[b] > zfront) zfront = zmax[b]
      if (ybot == "" || ymin[b] < ybot) ybot = ymin[b]
      if (ytop == "" || ymax[b] > ytop) ytop = ymax[b]
      if (ymin[b] >= yhi + 0 && (gap == "" || ymin[b] < gap)) gap = ymin[b]
      tile = xmax[b] - xmin[b]
      if (ymax[b] <= ylo + 0) {  # the fixed workpiece's tiles give the periodic cell along x
        if (x0 == "" || xmin[b] < x0) x0 = xmin[b]
        if (x1 == "" || xmax[b] > x1) x1 = xmax[b]
      }
    } else grains++
  }
  if (x0 == "") { print "vtp_side_view.awk: " FILENAME ": no plate below y = " ylo " um" > "/dev/stderr"; exit 1 }
  Lx = x1 - x0
  # The highest plate's x velocity: at its highest point.
  yhigh = ""
  for (p = 0; p < n["position"] / 3; p++) {
    if (yhigh == "" || a["position", 3 * p + 1] > yhigh) { yhigh = a["position", 3 * p + 1]; V = a["velocity", 3 * p] }
  }
  for (f = 0; f < faces; f++) {
    # Twice the signed area of the face's projection: > 0 when its outward normal has n_z > 0 (the loops of
    # geometry::ConvexPolyhedron run counter-clockwise seen from outside).
    area = 0
    for (j = off0[f]; j < off1[f]; j++) {
      p = a["connectivity", j]
      q = a["connectivity", j + 1 < off1[f] ? j + 1 : off0[f]]
      area += a["position", 3 * p] * a["position", 3 * q + 1] - a["position", 3 * q] * a["position", 3 * p + 1]
    }
    if (area <= 0) continue
    b = a["body_id", f]
    if (plate[b] && zmax[b] < zfront - 1e-6) continue
    file = plate[b] ? out ".plates" : out ".grains"
    for (k = -1; k <= 1; k++) {
      if (xmax[b] + k * Lx <= x0 || xmin[b] + k * Lx >= x1) continue
      emit(file, f, k * Lx)
    }
  }
  info = out ".info"
  if (gap == "") { print "vtp_side_view.awk: " FILENAME ": no plate above y = " yhi " um" > "/dev/stderr"; exit 1 }
  printf "x0=%.10g\nLx=%.10g\nybot=%.10g\nytop=%.10g\ns=%.10g\ntile=%.10g\ngrains=%d\ntiles=%d\nV=%.10g\ntime=%s\n", \
    x0, Lx, ybot, ytop, gap, tile, grains, tiles, V, a["TimeValue", 0] > info
}
