// Bearing connectors of a case text; see include/raceway/config/case_summary.hpp.
#include "raceway/config/case_summary.hpp"

#include <fmt/core.h>

#include "raceway/config/bearing_config.hpp"
#include "raceway/config/table_reader.hpp"
#include "raceway/core/error.hpp"

namespace raceway::config {

std::vector<BearingConnectorSummary> bearing_connectors(const std::string& case_text,
                                                        const std::string& origin) {
  const toml::table root_table = config::parse_toml_text(case_text, origin);
  config::TableReader root(root_table, origin, "");
  std::vector<BearingConnectorSummary> out;
  for (config::TableReader& connector : root.table_list("connector")) {
    // Only the keys this summary needs are read; the rest is the case reader's to check.
    try {
      if (connector.optional_string("type") != "bearing") continue;
    } catch (const InputError&) {
      continue;  // a type that is no string is no bearing
    }
    BearingConnectorSummary summary;
    // The default name is the one the case reader gives (io/case_config.cpp), so that it matches
    // the run's channel names (<name>.max_element_load, …).
    summary.name = fmt::format("bearing_{}", out.size() + 1);
    try {
      if (const auto name = connector.optional_string("name")) summary.name = *name;
      const auto between = connector.optional_string_list("between");
      if (!between || between->size() != 2) {
        connector.fail("between",
                       between ? "needs exactly two body names" : "required key is missing",
                       "between = [\"inner-ring body\", \"outer-ring body\"]");
      }
      summary.inner_body = (*between)[0];
      summary.outer_body = (*between)[1];
      auto bearing_table = connector.table("bearing");
      if (!bearing_table) {
        connector.fail(
            "bearing", "a bearing connector needs a [connector.bearing] table",
            "a table with catalogue = \"NAME\" or type, elements, element_diameter, ...");
      }
      // As the case reader does: the connector's own table and the built-in catalogue.
      summary.bearing = config::read_bearing(*bearing_table, config::Catalogue::builtin());
    } catch (const std::exception& error) {  // InputError, or a geometry the model rejects
      summary.error = error.what();
    }
    out.push_back(std::move(summary));
  }
  return out;
}

}  // namespace raceway::config
