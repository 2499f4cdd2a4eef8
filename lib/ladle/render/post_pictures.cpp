// SPDX-License-Identifier: MIT
#include "ladle/render/post_pictures.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "ladle/core/atomic_file.hpp"
#include "ladle/core/text.hpp"
#include "ladle/render/animation.hpp"
#include "ladle/render/scene.hpp"

namespace ladle::render {
namespace {

using analysis::Picture;
using analysis::Raster;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// A moment as the renderer draws it, with each pore's box for its close-up.
struct Moment {
  double time = 0;
  FillScene scene;
  std::vector<std::pair<Vec3, Vec3>> boxes;  ///< per scene.pore_ids
  std::vector<Real> volumes;                 ///< per scene.pore_ids
  Real resolution_volume = 0;                ///< (2 dx)^d: smaller air is below resolution
};

/// Close-ups are drawn of pores that once held ten resolution volumes ((2 dx)^d, the opening's
/// threshold): the many specks below that are one or two cells on a close-up and took two
/// thirds of the rendering time of the seed fill (106 pores). They set no pressure scale either.
constexpr double kCloseupResolutionVolumes = 10.0;

}  // namespace

/// What the drawing thread is handed: a snapshot's moment, or the fill time at the end.
struct Job {
  enum class Kind { Snapshot, FillTime, Stop } kind = Kind::Snapshot;
  Moment moment;
  int index = 0, picture = -1;
  bool final = false;
  std::vector<double> fill_time;
  std::vector<Label> marks;
  static Job of(Kind k) {
    Job j;
    j.kind = k;
    return j;
  }
};

struct PostPictures::State {
  CavityMask mask;
  std::vector<analysis::SolverBubble> bubbles;
  PicturePlan plan;
  std::optional<Renderer> renderer;  ///< made and used by the drawing thread alone (its GL context)
  std::optional<std::vector<std::uint8_t>> fill_time_png;
  std::optional<WebpAnimation> animation;
  std::vector<std::vector<std::uint8_t>> frame_png;
  std::vector<std::pair<int, std::vector<std::uint8_t>>> moment_png;  ///< report picture index, PNG
  std::vector<Picture> views;
  std::vector<std::pair<int, std::vector<std::uint8_t>>> closeups;   ///< pore id, PNG
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> timed;  ///< file name, PNG
  std::optional<Moment> previous;
  std::map<int, Real> largest;  ///< pore id -> its largest volume so far
  double seconds = 0;
  double frame_seconds = 0, closeup_seconds = 0;  ///< of `seconds`

  // The drawing thread: it draws one snapshot while the analysis reads the next.
  std::thread worker;
  std::mutex lock;
  std::condition_variable changed;
  std::deque<Job> jobs;
  std::exception_ptr error;

  State(const CavityMask& m, std::vector<analysis::SolverBubble> b, PicturePlan p)
      : mask(m), bubbles(std::move(b)), plan(std::move(p)) {
    worker = std::thread([this] { work(); });
  }
  ~State() {
    if (worker.joinable()) {
      push(Job::of(Job::Kind::Stop));
      worker.join();
    }
  }

  /// Queues a job; waits while two are queued, so that moments do not pile up in memory.
  void push(Job job) {
    std::unique_lock<std::mutex> l(lock);
    changed.wait(l, [&] { return jobs.size() < 2 || error; });
    jobs.push_back(std::move(job));
    changed.notify_all();
  }

  void work() {
    for (;;) {
      Job job;
      {
        std::unique_lock<std::mutex> l(lock);
        changed.wait(l, [&] { return !jobs.empty(); });
        job = std::move(jobs.front());
        jobs.pop_front();
        changed.notify_all();
      }
      if (job.kind == Job::Kind::Stop) return;
      if (error) continue;  // drain: the first error is rethrown by finish()
      try {
        const auto start = std::chrono::steady_clock::now();
        if (!renderer) renderer.emplace(mask);
        if (job.kind == Job::Kind::Snapshot) draw(job);
        else draw_fill_time(job);
        seconds += seconds_since(start);
      } catch (...) {
        std::lock_guard<std::mutex> l(lock);
        error = std::current_exception();
        changed.notify_all();
      }
    }
  }

  void draw(Job& job);
  void draw_fill_time(const Job& job);

  Frame frame(int side, PictureView view = PictureView::Isometric) const { return cavity_frame(mask, side, plan.up, view); }

  Moment moment(const analysis::SnapshotView& v) const {
    Moment m;
    m.time = v.time;
    m.scene.wet = *v.wet;
    m.resolution_volume = v.air->resolution_volume;
    const auto& air = *v.air;
    const auto& ids = *v.pore_ids;
    m.scene.air.assign(v.wet->size(), kNoAir);
    for (size_t c = 0; c < air.label.size(); ++c) {
      const int l = air.label[c];
      if (l < 0) continue;
      const auto kind = air.regions[size_t(l)].kind;
      m.scene.air[c] = kind == analysis::AirKind::Pore ? ids[size_t(l)]
                       : kind == analysis::AirKind::Vented ? kVentedAir : kBelowResolution;
    }
    const bool two_d = mask.dimension == 2;
    for (size_t r = 0; r < air.regions.size(); ++r) {
      if (air.regions[r].kind != analysis::AirKind::Pore || ids[r] <= 0) continue;
      const auto& g = air.regions[r];
      const analysis::SolverBubble* b = analysis::bubble_of_pore(bubbles, v.time, g);
      const double gauge = b ? b->pressure - plan.atmospheric_pressure : std::nan("");
      m.scene.pore_ids.push_back(ids[r]);
      m.scene.pore_gauge_pressure.push_back(gauge);
      m.boxes.emplace_back(g.bbox_min, g.bbox_max);
      m.volumes.push_back(g.volume);
      std::string text = "P" + std::to_string(ids[r]) + "  " +
                         printf_string("%.0f", g.volume * (two_d ? 1e6 : 1e9)) + (two_d ? " mm²" : " mm³");
      if (std::isfinite(gauge)) text += printf_string("  %+.2f kPa", gauge / 1e3);
      m.scene.labels.push_back({g.centroid, text});
    }
    // The pressure scale: the largest |gauge| of the pores of ten resolution volumes or more. A
    // collapsing speck's air may reach +100 kPa and would leave every real pore one colour.
    for (size_t k = 0; k < m.scene.pore_ids.size(); ++k)
      if (m.volumes[k] >= kCloseupResolutionVolumes * m.resolution_volume && std::isfinite(m.scene.pore_gauge_pressure[k]))
        m.scene.pressure_scale = std::max(m.scene.pressure_scale, std::abs(m.scene.pore_gauge_pressure[k]));
    m.scene.title = printf_string("t = %.3f s   %.1f %% full", v.time, 100 * v.wet_fraction);
    return m;
  }

  void closeup(const Moment& m, size_t k) {
    if (largest[m.scene.pore_ids[k]] < kCloseupResolutionVolumes * m.resolution_volume) return;
    const auto& [lo, hi] = m.boxes[k];
    const Vec3 margin = Vec3::Constant(std::max((hi - lo).maxCoeff(), 8 * mask.spacing));
    Frame f = frame(420);
    f.has_focus = true;
    f.focus_min = lo - margin;
    f.focus_max = hi + margin;
    if (mask.dimension == 2) {  // a square around the pore, whatever the cavity's shape
      f.focus_min.z() = f.focus_max.z() = 0;
      f.width = f.height = 420;
    }
    FillScene s = m.scene;
    s.labels = {m.scene.labels[k]};  // its own label only: neighbours' labels would overlap it
    s.title = "P" + std::to_string(s.pore_ids[k]) + printf_string(" at t = %.3f s", m.time);
    const auto start = std::chrono::steady_clock::now();
    closeups.emplace_back(s.pore_ids[k], analysis::encode_png(renderer->fill(s, f)));
    closeup_seconds += seconds_since(start);
  }
};

PostPictures::PostPictures(const CavityMask& mask, std::vector<analysis::SolverBubble> bubbles, PicturePlan plan)
    : s_(std::make_unique<State>(mask, std::move(bubbles), std::move(plan))) {}

PostPictures::~PostPictures() = default;

std::string PostPictures::timing() const {
  return printf_string("%.1f s (%zu frames %.1f s, %zu close-ups %.1f s, the rest %.1f s)", s_->seconds,
                       s_->frame_png.size(), s_->frame_seconds, s_->closeups.size(), s_->closeup_seconds,
                       s_->seconds - s_->frame_seconds - s_->closeup_seconds);
}

void PostPictures::on_snapshot(const analysis::SnapshotView& v) {
  Job job;
  job.moment = s_->moment(v);
  job.index = v.index;
  job.picture = v.picture;
  job.final = v.final;
  s_->push(std::move(job));
}

void PostPictures::State::draw(Job& job) {
  State& s = *this;
  Moment& m = job.moment;
  for (size_t k = 0; k < m.scene.pore_ids.size(); ++k)
    s.largest[m.scene.pore_ids[k]] = std::max(s.largest[m.scene.pore_ids[k]], m.volumes[k]);
  if (!job.final) {
    if (s.plan.animation) {
      const auto frame_start = std::chrono::steady_clock::now();
      Frame f = s.frame(s.plan.frame_side);
      f.fine = false;
      FillScene unlabelled = m.scene;  // the frames are small: the title only
      unlabelled.labels.clear();
      const Raster pic = s.renderer->fill(unlabelled, f);
      if (!s.animation) s.animation.emplace(f.width, f.height, s.plan.frame_ms);
      s.animation->add(pic);
      s.frame_png.push_back(analysis::encode_png(pic));
      s.frame_seconds += seconds_since(frame_start);
    }
    // Pores last seen in the previous snapshot get their close-up from it.
    if (s.previous) {
      const std::set<int> now(m.scene.pore_ids.begin(), m.scene.pore_ids.end());
      for (size_t k = 0; k < s.previous->scene.pore_ids.size(); ++k)
        if (!now.count(s.previous->scene.pore_ids[k])) s.closeup(*s.previous, k);
    }
  }
  // The report's picture and the --pictures one of a snapshot are the same picture: drawn once.
  const auto& timed = s.plan.timed_snapshots;
  const bool is_timed = !job.final && std::find(timed.begin(), timed.end(), job.index) != timed.end();
  if (job.picture >= 0 || is_timed) {
    std::vector<std::uint8_t> png = analysis::encode_png(s.renderer->fill(m.scene, s.frame(picture_side(s.mask))));
    if (is_timed) s.timed.emplace_back(printf_string("fill_t%.3f.png", m.time), png);
    if (job.picture >= 0) s.moment_png.emplace_back(job.picture, std::move(png));
  }
  if (job.final) {
    for (size_t k = 0; k < m.scene.pore_ids.size(); ++k) s.closeup(m, k);
    if (s.mask.dimension == 3)
      for (PictureView view : s.plan.views) {
        Picture p;
        p.id = "img-view-" + picture_view_word(view);
        p.time = m.time;
        p.caption = m.scene.title + ", " + picture_view_word(view) + " view";
        p.png = analysis::encode_png(s.renderer->fill(m.scene, s.frame(picture_side(s.mask), view)));
        s.views.push_back(std::move(p));
      }
  }
  s.previous = std::move(m);
}

/// The fill time, with the last-to-fill regions and the trapped pores marked, and in the views.
void PostPictures::State::draw_fill_time(const Job& job) {
  const std::string title = "fill time (first time wet)";
  const int side = picture_side(mask);
  fill_time_png = analysis::encode_png(renderer->fill_time(job.fill_time, job.marks, title, frame(side)));
  if (mask.dimension == 3)
    for (PictureView view : plan.views) {
      Picture p;
      p.id = "img-view-" + picture_view_word(view) + "-fill-time";
      p.caption = "Fill time, " + picture_view_word(view) + " view";
      p.png = analysis::encode_png(renderer->fill_time(job.fill_time, job.marks, title, frame(side, view)));
      views.push_back(std::move(p));
    }
}

void PostPictures::finish(analysis::RunAnalysis& run, const std::filesystem::path& post_dir) {
  State& s = *s_;
  Job fill_time = Job::of(Job::Kind::FillTime);
  fill_time.fill_time = run.fill_time;
  for (size_t k = 0; k < run.late.size() && k < 5; ++k)
    fill_time.marks.push_back({run.late[k].centroid, "L" + std::to_string(k + 1)});
  for (const auto* p : run.trapped()) fill_time.marks.push_back({p->last().region.centroid, "P" + std::to_string(p->id)});
  s.push(std::move(fill_time));
  s.push(Job::of(Job::Kind::Stop));
  s.worker.join();
  if (s.error) std::rethrow_exception(s.error);

  const auto start = std::chrono::steady_clock::now();
  const auto dir = post_dir / "pictures";
  ensure_writable_directory(dir, "pictures");
  // An earlier run's close-ups and frames would be read as this one's.
  for (const auto& folder : {dir, dir / "frames"}) {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
      const std::string name = e.path().filename().string();
      if (name.rfind("pore_", 0) == 0 || name.rfind("frame_", 0) == 0) std::filesystem::remove(e.path(), ec);
    }
  }
  for (auto& [index, png] : s.moment_png) {
    if (index < 0 || size_t(index) >= run.pictures.size()) continue;
    Picture& p = run.pictures[size_t(index)];
    p.png = std::move(png);
    write_bytes_atomically(dir / ("fill_" + std::to_string(index + 1) + ".png"), p.png);
  }
  if (s.fill_time_png) {
    run.fill_time_picture.png = std::move(*s.fill_time_png);
    write_bytes_atomically(dir / "fill_time.png", run.fill_time_picture.png);
  }
  for (const Picture& p : s.views) write_bytes_atomically(dir / (p.id.substr(4) + ".png"), p.png);
  for (const auto& [name, png] : s.timed) write_bytes_atomically(dir / name, png);
  run.view_pictures = std::move(s.views);
  for (const auto& [id, png] : s.closeups) {
    const std::string name = "pictures/pore_" + std::to_string(id) + ".png";
    write_bytes_atomically(post_dir / name, png);
    run.pore_pictures[id] = name;
  }
  if (s.animation && s.animation->frames() > 0) {
    std::filesystem::create_directories(dir / "frames");
    for (size_t k = 0; k < s.frame_png.size(); ++k)
      write_bytes_atomically(dir / "frames" / printf_string("frame_%04zu.png", k), s.frame_png[k]);
    write_bytes_atomically(dir / "fill.webp", s.animation->finish());
    run.animation = "pictures/fill.webp";
  }
  s.seconds += seconds_since(start);
  run.pictures_rendered = true;
  run.pictures_note = "Pictures rendered by VTK's OpenGL renderer in " + timing() + ", beside the analysis.";
}

}  // namespace ladle::render
