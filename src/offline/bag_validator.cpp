#include "edenet_localization/offline/bag_validator.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/NavSatFix.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "edenet_localization/GprScan.h"
#include "edenet_localization/ros/conversions.hpp"

namespace edenet::offline {

using node::fromMsg;

namespace {

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

// Findings by kind, in the order they were first seen.
class Findings {
 public:
  Finding& add(const std::string& kind, bool fatal, double stamp) {
    auto it = index_.find(kind);
    if (it == index_.end()) {
      it = index_.emplace(kind, list_.size()).first;
      Finding f;
      f.kind = kind;
      f.fatal = fatal;
      f.first_stamp = stamp;
      list_.push_back(f);
    }
    Finding& f = list_[it->second];
    ++f.count;
    return f;
  }
  std::vector<Finding> take() { return std::move(list_); }

 private:
  std::map<std::string, size_t> index_;
  std::vector<Finding> list_;
};

// Per-topic stamp order and gaps: a stamp that does not increase is "backwards"; a step
// longer than `max_gap` is a gap (with the longest one kept in the detail).
class StampTrack {
 public:
  StampTrack(std::string name, double max_gap) : name_(std::move(name)), max_gap_(max_gap) {}
  void push(double t, Findings* out) {
    if (seen_) {
      if (t <= last_) {
        out->add(name_ + " stamp backwards", false, t).detail = "stamps must increase; such messages are skipped";
        return;
      }
      if (max_gap_ > 0 && t - last_ > max_gap_) {
        longest_ = std::max(longest_, t - last_);
        out->add(name_ + " time gap", false, last_).detail =
            "longer than " + seconds(max_gap_) + ", longest " + seconds(longest_);
      }
    }
    seen_ = true;
    last_ = t;
  }

 private:
  std::string name_;
  double max_gap_;
  bool seen_ = false;
  double last_ = 0.0, longest_ = 0.0;
};

bool usableFix(const sensor_msgs::NavSatFix& f) { return edenet::geo::usable(fromMsg(f)); }  // as SurveyBag's

// False when a topic carries another message type than the builder reads.
bool checkTypes(const rosbag::Bag& bag, const SurveyTopics& topics, Findings* out, std::vector<std::string>* present) {
  const std::pair<std::string, std::string> expected[] = {{topics.scan, "edenet_localization/GprScan"},
                                                          {topics.odom, "nav_msgs/Odometry"},
                                                          {topics.pose, "geometry_msgs/PoseStamped"},
                                                          {topics.fix, "sensor_msgs/NavSatFix"}};
  bool ok = true;
  rosbag::View all(bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) {
    for (const auto& e : expected) {
      if (e.first.empty() || c->topic != e.first) continue;
      present->push_back(c->topic);
      if (c->datatype != e.second) {
        out->add("wrong message type", true, 0.0).detail = c->topic + " carries " + c->datatype + ", not " + e.second;
        ok = false;
      }
    }
  }
  return ok;
}

}  // namespace

bool BagReport::fatal() const {
  for (const Finding& f : findings) {
    if (f.fatal) return true;
  }
  return false;
}

const Finding* BagReport::find(const std::string& kind) const {
  for (const Finding& f : findings) {
    if (f.kind == kind) return &f;
  }
  return nullptr;
}

namespace {
std::string describe(const Finding& f, double t0) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  s << f.kind << ": " << f.count << (f.count == 1 ? " time" : " times");
  if (f.first_stamp != 0.0) s << ", first at t = " << f.first_stamp << " (+" << seconds(f.first_stamp - t0) << ")";
  if (!f.detail.empty()) s << " (" << f.detail << ")";
  return s.str();
}
}  // namespace

std::string BagReport::firstFatal() const {
  for (const Finding& f : findings) {
    if (f.fatal) return "bag " + path + ": " + describe(f, first_scan);
  }
  return "";
}

std::string BagReport::text() const {
  std::ostringstream s;
  s << "bag " << path << ": " << scans << " sweeps over " << seconds(last_scan - first_scan) << ", " << odometry
    << " odometry, " << poses << " poses, " << fixes << " fixes (" << usable_fixes << " usable); poses from "
    << (pose_source.empty() ? "nothing" : pose_source) << "\n";
  if (findings.empty()) s << "  no problems found\n";
  for (const Finding& f : findings) s << (f.fatal ? "  FATAL " : "  minor ") << describe(f, first_scan) << "\n";
  return s.str();
}

BagReport validateBag(const std::string& path, const SurveyTopics& topics, const ValidationOptions& options) {
  BagReport report;
  report.path = path;
  Findings out;
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw SurveyBagError("bag " + path + ": cannot be opened: " + e.what());
  }
  std::vector<std::string> present, wanted;
  for (const std::string* t : {&topics.scan, &topics.odom, &topics.pose, &topics.fix}) {
    if (!t->empty()) wanted.push_back(*t);
  }
  StampTrack scan_track("scan", options.max_scan_gap_s), odom_track("odometry", 0.0),
      pose_track("pose", options.max_pose_gap_s);
  StampTrack fix_track("fix", 0.0);  // outages are judged on usable fixes only, below
  std::vector<double> usable;        // stamps of usable fixes
  bool in_no_fix_run = false;
  size_t no_fix = 0;
  uint32_t channels = 0, samples = 0;
  double interval = 0.0;
  try {
    if (!checkTypes(bag, topics, &out, &present)) {  // the messages cannot be read as what they should be
      report.findings = out.take();
      return report;
    }
    rosbag::View view(bag, rosbag::TopicQuery(wanted));
    for (const rosbag::MessageInstance& m : view) {
      const std::string& topic = m.getTopic();
      if (topic == topics.scan) {
        const auto s = m.instantiate<edenet_localization::GprScan>();
        const double t = s->header.stamp.toSec();
        if (report.scans++ == 0) {
          report.first_scan = t;
          channels = s->channels;
          samples = s->samples;
          interval = s->sample_interval_ns;
          if (options.expected_channels > 0 && static_cast<int>(channels) != options.expected_channels) {
            out.add("channel count differs from the weights", true, t).detail =
                "sweeps have " + std::to_string(channels) + " channels, the weights expect " +
                std::to_string(options.expected_channels);
          }
        } else {
          if (s->channels != channels) {
            Finding& f = out.add("channel count change", true, t);
            if (f.count == 1) f.detail = std::to_string(channels) + " -> " + std::to_string(s->channels) + " channels";
          }
          if (s->samples != samples) {
            Finding& f = out.add("sample count change", false, t);
            if (f.count == 1) f.detail = std::to_string(samples) + " -> " + std::to_string(s->samples) + " samples";
          }
          if (s->sample_interval_ns != interval) {
            Finding& f = out.add("sample interval change", false, t);
            if (f.count == 1) f.detail = std::to_string(interval) + " -> " + std::to_string(s->sample_interval_ns) + " ns";
          }
          channels = s->channels;
          samples = s->samples;
          interval = s->sample_interval_ns;
        }
        report.last_scan = std::max(report.last_scan, t);
        scan_track.push(t, &out);
      } else if (topic == topics.odom) {
        ++report.odometry;
        odom_track.push(m.instantiate<nav_msgs::Odometry>()->header.stamp.toSec(), &out);
      } else if (topic == topics.pose) {
        ++report.poses;
        pose_track.push(m.instantiate<geometry_msgs::PoseStamped>()->header.stamp.toSec(), &out);
      } else if (topic == topics.fix) {
        ++report.fixes;
        const auto f = m.instantiate<sensor_msgs::NavSatFix>();
        const double t = f->header.stamp.toSec();
        fix_track.push(t, &out);
        if (usableFix(*f)) {
          in_no_fix_run = false;
          if (usable.empty() || t > usable.back()) usable.push_back(t);
        } else {
          ++no_fix;
          Finding* run = nullptr;
          if (!in_no_fix_run) run = &out.add("GPS no-fix run", false, t);
          in_no_fix_run = true;
          if (run) run->detail = "fixes with status below STATUS_FIX or no position are skipped";
        }
      }
    }
  } catch (const rosbag::BagException& e) {
    throw SurveyBagError("bag " + path + ": unreadable (truncated?): " + e.what());
  }
  report.usable_fixes = usable.size();

  // GPS outages: gaps between usable fixes, and the stretches of the scan span before the
  // first and after the last usable fix (a receiver that got its fix late).
  if (report.fixes > 0 && report.scans > 0) {
    std::vector<double> edges;
    edges.push_back(std::min(report.first_scan, usable.empty() ? report.first_scan : usable.front()));
    edges.insert(edges.end(), usable.begin(), usable.end());
    edges.push_back(std::max(report.last_scan, usable.empty() ? report.last_scan : usable.back()));
    double longest = 0.0;
    for (size_t i = 1; i < edges.size(); ++i) {
      const double gap = edges[i] - edges[i - 1];
      if (gap > options.max_fix_gap_s) {
        longest = std::max(longest, gap);
        out.add("GPS outage", false, edges[i - 1]).detail =
            "no usable fix for longer than " + seconds(options.max_fix_gap_s) + ", longest " + seconds(longest);
      }
    }
  }

  std::string missing;
  for (const std::string& t : wanted) {
    if (std::find(present.begin(), present.end(), t) == present.end()) missing += (missing.empty() ? "" : ", ") + t;
  }
  if (!missing.empty()) out.add("missing topic", false, 0.0).detail = missing;
  if (report.scans == 0) out.add("no scans", true, 0.0).detail = "no messages on " + topics.scan;
  if (options.need_odometry && report.odometry < 2) {
    out.add("no odometry", true, 0.0).detail =
        "window_spacing_m > 0 needs travelled distance from " + (topics.odom.empty() ? "an odometry topic" : topics.odom);
  }
  // The same choice SurveyBag makes: the pose topic when it has messages, otherwise GPS.
  if (report.poses >= 2) {
    report.pose_source = topics.pose;
  } else if (report.poses == 0 && report.usable_fixes >= 2) {
    report.pose_source = "GPS " + topics.fix;
  } else {
    out.add("no usable pose source", true, 0.0).detail =
        std::to_string(report.poses) + " poses on " + (topics.pose.empty() ? "<no pose topic>" : topics.pose) + ", " +
        std::to_string(report.usable_fixes) + " usable of " + std::to_string(report.fixes) + " fixes on " +
        (topics.fix.empty() ? "<no fix topic>" : topics.fix) + " (" + std::to_string(no_fix) + " without a fix)";
  }
  report.findings = out.take();
  return report;
}

}  // namespace edenet::offline
