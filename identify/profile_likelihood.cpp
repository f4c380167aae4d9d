// The profile likelihood walk (identify/profile_likelihood.h).
#include "identify/profile_likelihood.h"

#include <algorithm>
#include <cmath>

namespace yieldtrack::identify_detail {
namespace {

struct Point {
  double value = 0, delta = 0;
  Eigen::VectorXd theta;
  bool usable = false;
};

class ProfileWalk {
 public:
  ProfileWalk(const LeastSquaresProblem& problem, const ProfileRequest& request, double direction)
      : problem_(problem),
        request_(request),
        direction_(direction),
        free_(request.estimate.size(), true) {
    free_[request.parameter] = false;
    side_.lowest_theta = request.estimate;
  }

  ProfileSide run() {
    const int j = request_.parameter;
    const double centre = request_.estimate[j];
    const double bound = direction_ > 0 ? problem_.upper[j] : problem_.lower[j];
    const double room = std::abs(bound - centre);
    Point previous{centre, 0.0, request_.estimate, true};
    if (room == 0) return side_;  // on the bound: nothing beyond it
    const double se = request_.standard_error;
    const double t = std::sqrt(request_.threshold);
    double distance = std::isfinite(se) && se > 0 ? std::min(t * se, room) : 0.1 * room;
    for (int step = 0; step < 40; ++step) {
      const Point current = refit(centre + direction_ * distance, previous.theta);
      if (!current.usable) {
        side_.stopped_unusable = true;
        return side_;
      }
      if (current.delta >= request_.threshold) {
        side_.end = crossing(previous, current);
        return side_;
      }
      if (distance >= room) return side_;  // below the threshold up to the bound
      distance = std::min(room, next_distance(distance, current.delta));
      previous = current;
    }
    return side_;
  }

 private:
  Point refit(double value, const Eigen::VectorXd& from) {
    Eigen::VectorXd start = from;
    start[request_.parameter] = value;
    const LeastSquaresResult r = minimise(problem_, start, free_);
    Point p{value, 0.0, r.theta, r.usable};
    if (!r.usable) return p;
    p.delta = (r.sum_of_squares - request_.minimum) / request_.variance;
    side_.points.push_back({value, p.delta});
    if (p.delta < side_.lowest_delta) {
      side_.lowest_delta = p.delta;
      side_.lowest_theta = r.theta;
    }
    return p;
  }

  double next_distance(double distance, double delta) const {
    if (!(delta > 1e-12)) return 2 * distance;  // flat so far
    const double growth = std::sqrt(request_.threshold / delta) * 1.02;
    return distance * std::clamp(growth, 1.25, 4.0);
  }

  // Where sqrt(Delta) reaches sqrt(threshold) between a (below) and b (above),
  // linearly in sqrt(Delta); refined until Delta is within 2 % of the threshold.
  double crossing(Point below, Point above) {
    const double target = std::sqrt(request_.threshold);
    const auto close = [this](const Point& p) {
      return std::abs(p.delta - request_.threshold) <= 0.02 * request_.threshold;
    };
    for (int k = 0;; ++k) {
      const double sb = std::sqrt(std::max(below.delta, 0.0)), sa = std::sqrt(above.delta);
      const double x = below.value + (above.value - below.value) * (target - sb) / (sa - sb);
      if (close(above) || close(below) || k == 4) return x;
      const Point mid = refit(x, below.theta);
      if (!mid.usable) return x;
      (mid.delta < request_.threshold ? below : above) = mid;
    }
  }

  const LeastSquaresProblem& problem_;
  const ProfileRequest& request_;
  double direction_;
  std::vector<bool> free_;
  ProfileSide side_;
};

}  // namespace

ProfileSide profile_side(const LeastSquaresProblem& problem, const ProfileRequest& request,
                         double direction) {
  return ProfileWalk(problem, request, direction).run();
}

}  // namespace yieldtrack::identify_detail
