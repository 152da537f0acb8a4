// `ethoarena security …`: certificates and signed permissions for labs (docs/labs.md,
// "Certificates"), on components/framework/security. Owned by the labs area.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli_context.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/launch/labs.hpp"
#include "ethoarena/security/documents.hpp"
#include "ethoarena/security/pki.hpp"

namespace ethoarena::cli {
namespace {

std::chrono::seconds days(int n) {
  return std::chrono::hours(24) * n;
}

}  // namespace

void add_security_commands(CLI::App& app, Context& context) {
  auto* cmd = app.add_subcommand(
      "security", "DDS Security for labs: CAs, lab certificates, signed permissions");
  cmd->require_subcommand(1);

  {
    auto* init = cmd->add_subcommand(
        "init", "Create the identity CA, the permissions CA and the signed governance in --out");
    auto out = std::make_shared<std::string>();
    auto force = std::make_shared<bool>(false);
    auto org = std::make_shared<std::string>("ethoarena");
    auto valid = std::make_shared<int>(3650);
    init->add_option("--out", *out, "Security directory to create")->required();
    add_force_flag(*init, *force);
    init->add_option("--organisation", *org, "O= of every certificate (default ethoarena)");
    init->add_option("--days", *valid, "Validity of the CAs in days (default 3650)")
        ->check(CLI::Range(1, 36500));
    init->callback([=, &context] {
      security::InitOptions o;
      o.organisation = *org;
      if (o.organisation.empty() || o.organisation.size() > 64)
        throw Error(ErrorCategory::kUsage, "--organisation must be 1..64 characters");
      o.validity.not_after = days(*valid);
      o.output = checked_output(*out, "security init", *force);
      security::init_authority(*out, o);
      if (!context.quiet())
        std::printf("security: CAs and governance written to %s (keep ca/*_key.pem private)\n",
                    out->c_str());
    });
  }

  {
    auto* add = cmd->add_subcommand(
        "add-lab", "Issue a lab's identity certificate and signed permissions (DIR/labs/NAME)");
    auto name = std::make_shared<std::string>();
    auto dir = std::make_shared<std::string>("security");
    auto roles = std::make_shared<std::vector<std::string>>();
    auto writes = std::make_shared<std::vector<std::string>>();
    auto reads = std::make_shared<std::vector<std::string>>();
    auto valid = std::make_shared<int>(365);
    auto force = std::make_shared<bool>(false);
    add->add_option("name", *name, "Lab name (letters, digits, _ and -)")->required();
    add->add_option("--dir", *dir,
                    "Security directory made by `security init` (default ./security)");
    add->add_option("--role", *roles,
                    "Default permissions: arena, brain, device, observer, reader (repeatable)")
        ->delimiter(',');
    add->add_option("--may-write", *writes, "Topic patterns it may publish (comma-separated)")
        ->delimiter(',');
    add->add_option("--may-read", *reads,
                    "Topic patterns it may subscribe to (default ethoarena/*)")
        ->delimiter(',');
    add->add_option("--days", *valid, "Validity in days (default 365)")
        ->check(CLI::Range(1, 36500));
    add_force_flag(*add, *force);
    add->callback([=, &context] {
      security::LabRequest r;
      r.name = *name;
      for (const auto& role_name : *roles) {
        const auto role = launch::lab_role(role_name);
        if (!role)
          throw Error(ErrorCategory::kUsage,
                      fmt::format("--role {}: not a role (arena, brain, device, observer, reader)",
                                  role_name));
        for (auto& t : security::role_writes(*role))
          if (std::find(r.may_write.begin(), r.may_write.end(), t) == r.may_write.end())
            r.may_write.push_back(t);
      }
      r.may_write.insert(r.may_write.end(), writes->begin(), writes->end());
      r.may_read = reads->empty() ? security::role_reads(launch::LabRole::kReader) : *reads;
      if (roles->empty() && writes->empty() && reads->empty())
        throw Error(ErrorCategory::kUsage, "give --role or --may-write/--may-read");
      r.validity.not_after = days(*valid);
      const std::string lab_dir = (std::filesystem::path(*dir) / "labs" / *name).string();
      r.output = checked_output(lab_dir, "security add-lab", *force);
      security::add_lab(*dir, r);
      if (!context.quiet())
        std::printf(
            "security: lab '%s' (%s) may write [%s], read [%s]: %s\n", name->c_str(),
            security::certificate_subject(security::lab_files(*dir, *name).identity).c_str(),
            fmt::format("{}", fmt::join(r.may_write, ", ")).c_str(),
            fmt::format("{}", fmt::join(r.may_read, ", ")).c_str(), lab_dir.c_str());
    });
  }

  {
    auto* check = cmd->add_subcommand("check", "Check a lab's certificate and signed documents");
    auto name = std::make_shared<std::string>();
    auto dir = std::make_shared<std::string>("security");
    check->add_option("name", *name, "Lab name")->required();
    check->add_option("--dir", *dir, "Security directory (default ./security)");
    check->callback([=, &context] {
      const auto problems = security::check_lab(*dir, *name);
      for (const auto& p : problems)
        std::fprintf(stderr, "security: %s\n", p.c_str());
      if (!problems.empty()) {
        context.exit_code = exit_code::kDataErr;
      } else if (!context.quiet()) {
        std::printf("security: lab '%s' OK\n", name->c_str());
      }
    });
  }

  {
    auto* config = cmd->add_subcommand(
        "config", "Print the <Security> element of a lab's Cyclone DDS configuration");
    auto name = std::make_shared<std::string>();
    auto dir = std::make_shared<std::string>("security");
    config->add_option("name", *name, "Lab name")->required();
    config->add_option("--dir", *dir, "Security directory (default ./security)");
    config->callback(
        [=] { std::printf("%s\n", security::cyclone_security_xml(*dir, *name).c_str()); });
  }
}

}  // namespace ethoarena::cli
