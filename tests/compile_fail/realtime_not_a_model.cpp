// expect: satisfaction of .*ForcedModel<Model>
// RealtimeLoop requires a ForcedModel: this hand-written model has no check() or normalize().
#include <lumbricus/lumbricus.hpp>
struct NoChecks {
  using state_type = Eigen::Vector2d;
  using scalar_type = double;
  using force_type = Eigen::Vector2d;
  static state_type make_state() { return state_type::Zero(); }
  void derivative(const state_type& x, const force_type& f, state_type& dxdt, double) const {
    dxdt = f - x;
  }
};
int main() {
  const NoChecks m;
  lumbricus::RealtimeLoop<NoChecks> loop(m);
  return static_cast<int>(loop.ticks());
}
