#pragma once
#include <map>
#include <string>

namespace terrlab::msg {
/// The text of every IDL file of the contract, by file name ("clock.idl" -> its text), embedded at build time.
const std::map<std::string, std::string>& idl_files();
}  // namespace terrlab::msg
