#include "scenarios/runner/security_documents.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "common/dds/security.h"
#include "common/dds/topics.h"

namespace terrlab::runner {

namespace {

const char* kDomains = "<domains><id_range><min>0</min><max>232</max></id_range></domains>";

std::vector<std::string> data_topics() {
  std::vector<std::string> out;
  for (const auto& t : dds::all_topics()) {
    if (t.name != "ClockStep" && t.name != "ClockAck" && t.name != "ParticipantStatus" && t.name != "ScenarioConfig") {
      out.push_back(t.name);
    }
  }
  return out;
}

void add(std::vector<std::string>& list, const std::vector<std::string>& topics) {
  for (const auto& t : topics) {
    if (std::find(list.begin(), list.end(), t) == list.end()) list.push_back(t);
  }
}

void topics_xml(std::ostringstream& out, const char* what, const std::vector<std::string>& topics) {
  if (topics.empty()) return;
  out << "        <" << what << "><topics>";
  for (const auto& t : topics) out << "<topic>" << t << "</topic>";
  out << "</topics></" << what << ">\n";
}

}  // namespace

TopicGrant grant_for(const std::string& name, const std::vector<std::string>& extra_publish) {
  for (const auto& t : extra_publish) dds::topic_info(t);  // throws naming an unknown topic
  TopicGrant g;
  if (name == "terrlab") {
    g.publish = {"ClockStep", "ScenarioConfig"};
    for (const auto& t : dds::all_topics()) g.subscribe.push_back(t.name);
    add(g.publish, extra_publish);
    return g;
  }
  g.publish = {"ClockAck", "ParticipantStatus"};
  g.subscribe = {"ClockStep", "ScenarioConfig"};
  if (name == "vehicle_sim") {
    add(g.publish, {"VehicleTruth"});
    add(g.subscribe, {"NavSolution"});
  } else if (name == "sensor_sim") {
    add(g.publish, {"BathyPing", "SensorInfo"});
    add(g.subscribe, {"VehicleTruth"});
  } else if (name == "ins_bridge") {
    add(g.publish, {"NavSolution"});
    add(g.subscribe, {"VehicleTruth", "PositionFix"});
  } else if (name.rfind("nav_", 0) == 0) {
    add(g.publish, {"PositionFix", "FilterSnapshot"});
    add(g.subscribe, {"NavSolution", "BathyPing", "SensorInfo"});
  } else {
    add(g.subscribe, data_topics());
  }
  add(g.publish, extra_publish);
  return g;
}

std::string governance_xml() {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<!-- TerrLab domain governance (made by terrlab certs): only authenticated participants, everything encrypted -->\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"omg_shared_ca_domain_governance.xsd\">\n"
         "  <domain_access_rules>\n"
         "    <domain_rule>\n"
         "      " << kDomains << "\n"
         "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
         "      <enable_join_access_control>true</enable_join_access_control>\n"
         "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
         "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
         "      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>\n"
         "      <topic_access_rules>\n"
         "        <topic_rule>\n"
         "          <topic_expression>*</topic_expression>\n"
         "          <enable_discovery_protection>true</enable_discovery_protection>\n"
         "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
         "          <enable_read_access_control>true</enable_read_access_control>\n"
         "          <enable_write_access_control>true</enable_write_access_control>\n"
         "          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
         "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
         "        </topic_rule>\n"
         "      </topic_access_rules>\n"
         "    </domain_rule>\n"
         "  </domain_access_rules>\n"
         "</dds>\n";
  return out.str();
}

std::string permissions_xml(const std::string& name, const TopicGrant& grant, const std::string& not_before_utc,
                            const std::string& not_after_utc) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<!-- TerrLab permissions of participant '" << name << "' (made by terrlab certs) -->\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"omg_shared_ca_permissions.xsd\">\n"
         "  <permissions>\n"
         "    <grant name=\"" << name << "\">\n"
         "      <subject_name>" << dds::subject_name(name) << "</subject_name>\n"
         "      <validity><not_before>" << not_before_utc << "</not_before><not_after>" << not_after_utc
      << "</not_after></validity>\n"
         "      <allow_rule>\n"
         "        " << kDomains << "\n";
  topics_xml(out, "publish", grant.publish);
  topics_xml(out, "subscribe", grant.subscribe);
  out << "      </allow_rule>\n"
         "      <default>DENY</default>\n"
         "    </grant>\n"
         "  </permissions>\n"
         "</dds>\n";
  return out.str();
}

}  // namespace terrlab::runner
