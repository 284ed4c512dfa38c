#include "app/frame_peers.hpp"

namespace crater {

namespace {
class FramePeer final : public SnapshotSink {
 public:
  FramePeer(SnapshotFields fields, std::int64_t interval) : fields_(fields), interval_(interval) {}
  SnapshotFields fields() const override { return fields_; }
  std::int64_t interval() const override { return interval_; }
  void write(const Snapshot&) override {}
  void resume(const RunInfo&, const ResumePoint&) override {}

 private:
  SnapshotFields fields_;
  std::int64_t interval_;
};
}  // namespace

std::vector<std::unique_ptr<SnapshotSink>> frame_peers(const std::vector<std::unique_ptr<SnapshotSink>>& sinks) {
  std::vector<std::unique_ptr<SnapshotSink>> out;
  for (const auto& s : sinks) out.push_back(std::make_unique<FramePeer>(s->fields(), s->interval()));
  return out;
}

}  // namespace crater
