// Reads an XML deck into a Teuchos::ParameterList, strictly: Teuchos' XML parser tokenizes the
// file, and we convert each <Parameter> ourselves so that "12x" is not taken as 12, a
// duplicate name is an error rather than a silent overwrite, and every failure is one
// InputError line naming the parameter's path.
#pragma once
#include <string>

#include <Teuchos_ParameterList.hpp>

namespace pbxshock {

Teuchos::ParameterList read_deck_file(const std::string& path);
Teuchos::ParameterList read_deck_string(const std::string& xml, const std::string& source_name);
// Sets list[name] from the text of a value of XML type `type` (int, double, string, bool), with
// the reader's strict parsing and messages; `path` names the parameter in them. The
// command-line overrides (deck_overrides.hpp) go through it too.
void set_parameter_text(Teuchos::ParameterList& list, const std::string& name, const std::string& path,
                        const std::string& type, const std::string& value);

}  // namespace pbxshock
