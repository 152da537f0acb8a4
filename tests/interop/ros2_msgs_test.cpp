// Keeps the ROS 2 package idl/ros2 (ethoarena_msgs) in step with our DDS IDL: every msg/X.msg has
// exactly the fields of struct X of idl/sst/sst.idl, in the same order, with the ROS 2 type that
// corresponds to the IDL type (double -> float64, string<N> -> string<=N, sequence<T, N> ->
// T[<=N]). Pure file parsing: no DDS, no ROS 2 needed.

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

using Fields = std::vector<std::pair<std::string, std::string>>;  // (name, ROS 2 type)

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\n");
  const auto e = s.find_last_not_of(" \t\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

/// The ROS 2 .msg spelling of an IDL type (the subset our IDL uses).
std::string ros2_type(std::string idl) {
  idl = std::regex_replace(trim(idl), std::regex(R"(\s+)"), " ");
  static const std::map<std::string, std::string> kPrimitive{
      {"double", "float64"}, {"float", "float32"}, {"boolean", "bool"},  {"octet", "byte"},
      {"uint8", "uint8"},    {"int8", "int8"},     {"uint16", "uint16"}, {"int16", "int16"},
      {"uint32", "uint32"},  {"int32", "int32"},   {"uint64", "uint64"}, {"int64", "int64"},
      {"string", "string"}};
  if (auto it = kPrimitive.find(idl); it != kPrimitive.end()) return it->second;
  std::smatch m;
  if (std::regex_match(idl, m, std::regex(R"(string ?< ?(\d+) ?>)")))
    return "string<=" + m[1].str();
  if (idl.rfind("sequence", 0) == 0) {
    const auto open = idl.find('<');
    const auto close = idl.rfind('>');
    const std::string inner = idl.substr(open + 1, close - open - 1);
    // Split at the last top-level comma: "string<48>, 64" -> ("string<48>", "64").
    int depth = 0;
    std::size_t comma = std::string::npos;
    for (std::size_t i = 0; i < inner.size(); ++i) {
      if (inner[i] == '<') ++depth;
      if (inner[i] == '>') --depth;
      if (inner[i] == ',' && depth == 0) comma = i;
    }
    if (comma == std::string::npos) return ros2_type(inner) + "[]";
    return ros2_type(inner.substr(0, comma)) + "[<=" + trim(inner.substr(comma + 1)) + "]";
  }
  return idl;  // a struct of the same module
}

/// Every struct of an IDL file: name -> fields with their ROS 2 types.
std::map<std::string, Fields> idl_structs(const std::string& text) {
  std::string s = std::regex_replace(text, std::regex(R"(//[^\n]*)"), "");
  s = std::regex_replace(s, std::regex(R"(@\w+(\([^)]*\))?)"), "");
  std::map<std::string, Fields> out;
  const std::regex head(R"(struct\s+(\w+)\s*\{)");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), head); it != std::sregex_iterator();
       ++it) {
    const auto body_begin = static_cast<std::size_t>(it->position() + it->length());
    const auto body_end = s.find('}', body_begin);
    std::stringstream body(s.substr(body_begin, body_end - body_begin));
    Fields fields;
    for (std::string member; std::getline(body, member, ';');) {
      member = trim(member);
      if (member.empty()) continue;
      const auto space = member.find_last_of(" \t\n>");
      fields.emplace_back(trim(member.substr(space + 1)), ros2_type(member.substr(0, space + 1)));
    }
    out[(*it)[1]] = fields;
  }
  return out;
}

Fields msg_fields(const std::string& text) {
  Fields fields;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) {
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    std::stringstream words(line);
    std::string type, name;
    words >> type >> name;
    fields.emplace_back(name, type);
  }
  return fields;
}

const std::filesystem::path kIdl = ETHOARENA_SOURCE_DIR "/idl";

TEST(Ros2Msgs, EveryMessageMirrorsTheIdlStructOfItsName) {
  const auto structs = idl_structs(read(kIdl / "sst" / "sst.idl"));
  ASSERT_TRUE(structs.count("DogState")) << "the IDL parser found no DogState";
  int messages = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kIdl / "ros2" / "msg")) {
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(entry.path().string());
    ASSERT_TRUE(structs.count(name)) << "no struct " << name << " in idl/sst/sst.idl";
    EXPECT_EQ(msg_fields(read(entry.path())), structs.at(name));
    ++messages;
  }
  EXPECT_EQ(messages, 6);
}

// The bridge's DDS form of ethoarena_msgs (idl/ros2_dds, struct X_ in ethoarena_msgs::msg::dds_) is
// what rosidl would generate from msg/X.msg: same fields, same types.
TEST(Ros2Msgs, BridgeDdsTypesMirrorTheMessages) {
  const std::string text = read(kIdl / "ros2_dds" / "ros2_dds.idl");
  const auto begin = text.find("module ethoarena_msgs");
  ASSERT_NE(begin, std::string::npos);
  const auto structs = idl_structs(text.substr(begin));
  int messages = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kIdl / "ros2" / "msg")) {
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    ASSERT_TRUE(structs.count(name + "_")) << "no struct " << name << "_ in idl/ros2_dds";
    Fields expected = msg_fields(read(entry.path()));
    for (auto& [field, type] : expected)  // nested ethoarena_msgs types carry the suffix
      if (!type.empty() && std::isupper(static_cast<unsigned char>(type[0])))
        type.insert(type.find_first_of("[") == std::string::npos ? type.size() : type.find('['),
                    "_");
    EXPECT_EQ(structs.at(name + "_"), expected);
    ++messages;
  }
  EXPECT_EQ(messages, 6);
}

TEST(Ros2Msgs, TheMessagesNamedByTheIssueAreThere) {
  for (const char* m :
       {"DogState", "DogInfo", "NamedValue", "ObserverEvent", "ObserverSummary", "OperatorCommand"})
    EXPECT_TRUE(std::filesystem::exists(kIdl / "ros2" / "msg" / (std::string(m) + ".msg"))) << m;
}

TEST(Ros2Msgs, PackageListsEveryMessage) {
  const std::string cmake = read(kIdl / "ros2" / "CMakeLists.txt");
  for (const auto& entry : std::filesystem::directory_iterator(kIdl / "ros2" / "msg"))
    EXPECT_NE(cmake.find("msg/" + entry.path().filename().string()), std::string::npos)
        << entry.path().filename();
  EXPECT_NE(read(kIdl / "ros2" / "package.xml").find("<name>ethoarena_msgs</name>"),
            std::string::npos);
}

TEST(Ros2Msgs, TypeMappingOfTheIdlSubset) {
  EXPECT_EQ(ros2_type("double"), "float64");
  EXPECT_EQ(ros2_type("string<32>"), "string<=32");
  EXPECT_EQ(ros2_type("sequence<double, 64>"), "float64[<=64]");
  EXPECT_EQ(ros2_type("sequence<string<48>, 64>"), "string<=48[<=64]");
  EXPECT_EQ(ros2_type("sequence<octet>"), "byte[]");
}

}  // namespace
