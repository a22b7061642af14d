// Every report-key table of docs/ that is generated from result declarations
// (io/result_fields.h): the doc, the block's name (`<!-- results: NAME -->` ...
// `<!-- /results -->`) and its rows. io_tests (DocsTables) checks each block against
// its rows and rewrites them with RGESO_UPDATE_DOCS=1.
#pragma once

#include <string>
#include <vector>

#include "io/result_fields.h"

namespace rgeso::io {

struct ResultTable {
  std::string doc;   // path below the source tree, e.g. docs/report.md
  std::string name;  // the block's name
  std::vector<ResultKeyRow> rows;
};

std::vector<ResultTable> result_tables();

}  // namespace rgeso::io
