#pragma once
/// Every recorded sample of a TerrLab topic in record.mcap, in file order, with its topic; channels that are
/// not TerrLab topics are skipped. The one walk over a recording that evaluation and the report data share.
#include <filesystem>
#include <functional>

#include "common/dds/topics.h"
#include "common/mcap/reader.h"

namespace terrlab::runner {

/// Throws what mcap::Reader throws (naming the file).
void for_each_recorded_sample(const std::filesystem::path& record,
                              const std::function<void(const dds::TopicInfo&, const mcap::Message&)>& fn);

}  // namespace terrlab::runner
