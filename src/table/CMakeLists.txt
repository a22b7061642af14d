# Gain tables over operating grids (docs/batch.md): the grid (row-major indices,
# shards, cells, multilinear interpolation, the basin-jump rule) and the evaluation of
# one point (tune or margins, robust check) on parsed configs; no JSON (io expands the
# axes on the config text). Depends on tuning, robust and digital (points on the
# sampled-data loop).
rgeso_add_area(table
  SOURCES
    cell.cpp
    grid.cpp
    point.cpp
  HEADERS
    cell.h
    grid.h
    options.h
    point.h
  PUBLIC_LIBS
    rgeso_tuning
    rgeso_robust
    rgeso_digital)
