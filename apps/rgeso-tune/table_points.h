// Shared by `table` and `merge` (defined in cmd_table.cpp): the point reports of a
// table read back from its output directories.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/command_setup.h"

namespace rgeso::app {

// A directory given to `merge` (or a table's own) that cannot be used; exit 2.
struct BadTableDirectory : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Prints "rgeso-tune: <message>" for a BadTableDirectory thrown by body and returns
// exit 2; otherwise body's result.
int guarded_directories(const std::function<int()>& body);

// points[i] = the report of point i, read from <dir>/points/<i>.json of the one
// directory holding it. Throws BadTableDirectory naming the file or index for
// a directory without points/, a file that is not <index>.json, an index outside the
// table, a truncated file, a point of another config (foreign), a point in two
// directories (duplicated) and points in none (missing).
std::vector<io::json> collect_table_points(const io::TablePlan& plan, const std::vector<std::string>& dirs);

}  // namespace rgeso::app
