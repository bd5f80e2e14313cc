#pragma once
// PTracking's global estimation: the beliefs that any subset of cameras sent within the last
// freshness_s become tracks with stable global identities. A camera that is late or dead is
// simply not in the fusion: it never waits.
//
// Each global track is a constant-velocity Kalman filter. At every update, camera by camera,
// that camera's components are matched to the tracks (Hungarian on Mahalanobis distance, with
// the track's and the component's covariances, gated; a camera gives a track at most one
// component) and fused into them, as Student-t measurements: a view far off pulls less than a
// Gaussian would. Components that no track explains are grouped across cameras (at most one per
// camera, Mahalanobis-gated) into new tentative tracks, which are confirmed after
// hits_to_confirm beliefs of one camera (where two cameras see the place, once the latest beliefs
// of two have it) and deleted after max_coast_s unseen. Cameras need not be in step: each belief
// is fused at the fusion's stamp, moved there by its own velocities. Two tracks that the cameras
// share out between them and no camera ever sees apart are one person twice, and are merged.
//
// Why not the paper's "sample the mixture, KClusterize" (measured and dropped, docs/tracking.md):
// views disagree by up to 1.5 m along their viewing rays (PETS09-S2L1, views 3 and 8), which one isotropic cluster
// scale cannot absorb without merging neighbours. The covariances say which way each view is
// unsure, so two views seen from different directions pin a person down between them.

#include <cstdint>
#include <map>
#include <span>
#include <utility>
#include <vector>

#include "metrics/hungarian.h"
#include "tracking/cv_kalman.h"
#include "tracking/messages.h"

namespace intent::tracking {

struct GlobalFusionParams {
  // A belief older than this (data stamp against the fusion's) is not fused, and its camera is
  // not live. It bounds how late a camera may be and still count: one 200 ms behind the others
  // with up to one frame of jitter (PETS: 143 ms) delivers data up to 0.34 s old.
  double freshness_s = 0.5;
  // A belief is fused at the fusion's stamp, each component moved there by its own velocity over
  // the belief's age; what that velocity may be off by (m/s) widens the component by
  // (belief_speed_std_mps x age)^2 on each axis. A camera whose data arrive late or out of step
  // with the others then still meets them where the person is now. Age 0: unchanged.
  double belief_speed_std_mps = 0.5;
  double gate_sigma = 3.0;  // Mahalanobis gate for component-to-track and component-to-component
  // A view's error has a long tail: PETS09-S2L1 view 3's foot points are a median 0.37 m from
  // the person but 1.45 m at the 90th percentile, and 5.6 % lie beyond 3 sigma of their own
  // covariance (a Gaussian: 1.1 %). Each update therefore treats a component as Student-t with
  // measurement_dof degrees of freedom: one d sigma from the track is fused with its covariance
  // widened by (dof + d^2) / (dof + 2) when that is more than 1 (never narrowed), so that a view
  // 2 m off along its ray pulls a track that another view pins down much less. 4 is the usual
  // robust choice (Lange, Little & Taylor 1989). 0: Gaussian.
  double measurement_dof = 4.0;
  double acceleration_noise_mps2 = 1.5;  // a walking person's manoeuvres
  double initial_speed_std_mps = 1.5;    // velocity uncertainty of a new track
  // Delayed birth: a track is reported once one camera has seen it in this many of its beliefs
  // (counted per camera, so that three cameras each reporting a person once within a frame are
  // not three frames of evidence).
  int hits_to_confirm = 2;
  double max_coast_s = 1.0;  // deleted after this long unseen
  // Whether a missed track is still there: every camera that watches its place without
  // reporting the person is evidence of absence, and the evidence grows with the time watched,
  // not with the number of frames or of updates, so a camera at 2 Hz and one at 30 Hz count
  // alike however often update() runs. Each such camera halves the odds that the person is
  // there every miss_halving_s of the time its new belief covers (since its previous belief, at
  // most freshness_s) (detectors miss a visible person for a frame or two; PETS at 7 fps: about
  // one frame in two while occluded).
  // An update sets the existence back to existence_on_update. A confirmed track is reported (at
  // its prediction when missed) while its existence is at least report_existence: with one
  // camera about 0.6 s, with three overlapping views about one frame.
  double miss_halving_s = 0.15;
  double existence_on_update = 0.95;
  double report_existence = 0.5;
  // Occlusion groups, when frames are available (the track has learned its colours). A missed
  // track within occlusion_distance_m of a track that was updated is hidden behind that person,
  // not gone: the cameras' misses are no evidence of absence, it follows the group (the
  // occluder's position as a pseudo-measurement that uncertain), it is not reported (next to
  // someone seen it could as well be their duplicate) and it is kept for up to max_occluded_s
  // unseen. Without colours a missed track next to another is as likely a duplicate of it, so
  // no groups are formed.
  double occlusion_distance_m = 1.0;
  double max_occluded_s = 3.0;
  // Appearance, when beliefs carry colour histograms (frames available): association adds
  // (Bhattacharyya distance / appearance_std)^2 to the squared Mahalanobis distance, so that when a
  // group splits the identities go back to the people whose colours they carry. A track learns its
  // appearance at appearance_learning_rate per update, only while nobody is within
  // occlusion_distance_m (a group's blob is not anyone's colours).
  double appearance_std = 0.2;
  double appearance_learning_rate = 0.1;
  // Where two or more cameras see the floor, a new track must be supported by two of them at once
  // before it is confirmed: both cameras' latest beliefs have it. One camera's ghost (a
  // reflection, a false detection, a second component on one person) is not a person, and two
  // cameras that each once saw something near there, one of which has since sent a belief
  // without it, are not two cameras seeing it. Whether the two beliefs came in one fusion step
  // or in two (cameras out of step, one late) does not matter. Only applies to cameras whose
  // field of view is known (setFieldOfView).
  bool confirm_across_views = true;
  // Duplicates: two confirmed tracks within gate_sigma of each other (both tracks' covariances
  // plus those of the components that last updated them, because a track fed by one view carries
  // that view's calibration error), both supported by some camera's latest belief but never by
  // the same camera, for merge_after_s, are one person that the views disagree about: the
  // younger is fused into the older. One camera's belief having both shows two people. Tentative
  // tracks are merged the same way: each is one camera's view of the person the other camera
  // keeps from confirmation. 0: never merged.
  double merge_after_s = 0.5;
};

class GlobalFusion {
 public:
  explicit GlobalFusion(const GlobalFusionParams& params = {});

  // The latest belief of a camera (older ones from it are replaced). Throws
  // std::invalid_argument for a version this code does not understand or a non-finite stamp.
  void receive(const Belief& belief);
  void receive(int camera, double stamp_s, std::span<const BeliefComponent> components);
  // The floor a camera sees (its image border traced onto the ground), for confirm_across_views.
  void setFieldOfView(int camera, std::vector<Vec2> ground_polygon);
  // Fuses what is fresh at stamp_s (increasing). Returns the confirmed tracks that are likely
  // still there: the ones updated, and missed ones at their prediction (with no cameras).
  std::vector<Track> update(double stamp_s);
  // Cameras whose beliefs were fresh at the last update (each belief is fused only once).
  const std::vector<int>& lastCameras() const { return last_cameras_; }

 private:
  struct GlobalTrack {
    std::uint64_t id;
    CvKalman filter;
    std::map<int, int> hits;  // per camera, the beliefs of it that updated this track
    double born_s, last_seen_s;
    std::vector<int> cameras;  // that updated it at the current stamp
    // The cameras whose latest fresh belief updated it (sorted): what the cross-view rules ask of
    // "seen by two cameras at once", however the beliefs fell into fusion steps.
    std::vector<int> support;
    bool confirmed = false;
    double existence = 0.0;             // probability that the person is still there
    bool occluded = false;              // missed while next to someone who was seen
    Appearance appearance;              // learned colour histogram; empty until seen with one
    Covariance2 last_measurement_m2{};  // covariance of the component that last updated it
  };
  // The time covered by the new beliefs of the cameras fused at this stamp that see `where`
  // (every camera whose field of view is unknown), summed over the cameras, s.
  double watchedSeconds(Vec2 where) const;
  bool confirmable(const GlobalTrack& t) const;
  // After the association: each camera with a new belief supports the tracks it updated and no
  // others; a camera no longer live supports none.
  void updateSupport();
  struct Unexplained {
    int camera;
    BeliefComponent component;
  };
  // Matches one camera's components to the tracks and fuses them in; appends what no track explains.
  void associate(int camera, std::span<const BeliefComponent> components, double stamp_s,
                 std::vector<Unexplained>& unexplained);
  // New tentative tracks from what no track explained, one component per camera each.
  // The pairs of tracks and this belief's components inside the gate, with their costs
  // (global_fusion_gate.cpp).
  void gatedPairs(std::span<const BeliefComponent> components, std::span<const Vec2> track_position,
                  std::span<const double> track_trace, double gate, std::vector<metrics::GatedPair>& out) const;
  void birth(std::span<const Unexplained> unexplained, double stamp_s);
  // The Kalman update with a component as a Student-t measurement (measurement_dof).
  void correct(GlobalTrack& t, const GaussianComponent& g) const;
  // A belief's components moved to stamp_s by their velocities (the belief itself when not older).
  std::span<const BeliefComponent> shiftedTo(const Belief& belief, double stamp_s);
  // Fuses pairs of tracks that have been one person's duplicates for merge_after_s, in one
  // MergePass (global_fusion_merge.cpp).
  void mergeDuplicates(double stamp_s);
  // After the association at stamp_s: whether the track is hidden behind someone, its existence
  // from this update's evidence, its confirmation; appends it to `out` when it is reported.
  void judge(GlobalTrack& t, double stamp_s, std::vector<Track>& out);
  class MergePass;

  GlobalFusionParams params_;
  std::map<int, Belief> latest_;
  std::map<int, double> fused_stamp_;  // per camera, the stamp of the belief last fused
  std::map<int, std::vector<Vec2>> field_of_view_;
  std::vector<GlobalTrack> tracks_;
  // Pairs of track ids (smaller first) that look like one person twice, and since when.
  std::map<std::pair<std::uint64_t, std::uint64_t>, double> duplicate_since_;
  std::uint64_t next_id_ = 1;
  std::vector<int> last_cameras_;
  std::vector<int> fused_cameras_;        // the cameras whose beliefs were new at the last update
  std::vector<double> fused_watched_s_;   // for each of them, the time its new belief covers
  std::vector<BeliefComponent> shifted_;  // scratch: a belief's components moved to the fusion's stamp
  double last_stamp_ = 0.0;
  bool started_ = false;
};

}  // namespace intent::tracking
