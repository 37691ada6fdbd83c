#pragma once
/// @file
/// @brief Viscous and lift-type hydrodynamic coefficients by name: every term of the paper's
/// Eq. (3) and Eq. (8), and the speed-proportional (lift) and cross-coupling terms of Fossen's
/// and Prestero's models.

#include <array>
#include <string>
#include <string_view>

#include <lumbricus/core/error.hpp>
#include <lumbricus/core/types.hpp>

namespace lumbricus {

/// @brief Hydrodynamic (viscous and lift-type) coefficients, stored positive where they damp.
///
/// The damping term d(nu_r) = D(nu_r) nu_r (term(), on the left-hand side of Fossen's equation)
/// has the rows below; the load on the body is load() = -d(nu_r), with nu_r = [u v w p q r] the
/// body velocity relative to the water:
///
///     X: X_u u + X_uu u|u| + X_vv v^2 + X_rr r^2 + X_vr v r + X_ww w^2 + X_qq q^2 + X_wq w q
///     Y: Y_v v + Y_r r + Y_v|v| v|v| + Y_r|r| r|r| + Y_v|r| v|r|
///        + Y_uv u v + Y_ur u r + Y_wp w p + Y_pq p q
///     Z: Z_w w + Z_|w| |w| + Z_q q + Z_w|w| w|w| + Z_ww w^2 + Z_w|q| w|q| + Z_q|q| q|q|
///        + Z_uw u w + Z_uq u q + Z_vp v p + Z_rp r p
///     K: K_p p + K_p|p| p|p|
///     M: M_w w + M_|w| |w| + M_q q + M_w|w| w|w| + M_ww w^2 + M_w|q| w|q| + M_q|q| q|q|
///        + M_uw u w + M_uq u q + M_vp v p + M_rp r p
///     N: N_v v + N_r r + N_v|v| v|v| + N_r|r| r|r| + N_v|r| v|r|
///        + N_uv u v + N_ur u r + N_wp w p + N_pq p q
///
/// **Sign rule (one for every coefficient)**: each enters the load with a minus sign,
/// load_row = -(sum of coefficient x term). For the coefficients the paper names (Eq. 3, 8)
/// this is the paper's positive notation. For all the others (the lift-type Y_uv, Y_ur, Z_uw,
/// Z_uq, M_uw, M_uq, N_uv, N_ur and the cross terms) the stored value is the **negative of the
/// hydrodynamic derivative** in Fossen's / Prestero's notation: c = -dF/d(term), e.g.
/// Prestero's Y_uv = -28.6 kg/m is stored as 28.6, and his M_ww = +3.18 kg (for M_w|w|) as
/// -3.18. So a positive Y_uv, Z_uw (sway / heave lift) or Y_ur, N_ur, M_uq, Z_uq opposes the
/// motion when u > 0, like a damping term. The added-mass parts of Fossen's and Prestero's
/// combined coefficients (e.g. the Munk moment in N_uv, X_udot in Y_ur, all of X_wq, Y_wp,
/// Z_vp, M_rp, N_pq for a body of revolution) are NOT entered here: the models compute them
/// from M_A through C_A(nu_r) nu_r; enter only the viscous and lift parts. Prestero writes Y_vv
/// for Y_v|v| (and X_uu, Z_ww, M_qq, ... likewise); the library's names keep the paper's meaning
/// (Z_ww is w^2), so give his quadratic drag terms under their |.| names. K_pp is accepted
/// for K_p|p|, X_u|u| for X_uu.
///
/// Units: X, Y, Z rows force [N] per term unit, K, M, N rows moment [N m]: e.g. Y_uv [kg/m],
/// Y_ur [kg/rad], N_uv [kg], N_ur [kg m/rad], Y_v [N s/m], N_r|r| [kg m^2/rad^2].
///
/// @note Eq. (3) and Eq. (8) of the paper. The paper writes the surge drag as X_uu u^2; the
/// library uses the odd extension X_uu u|u| so that reverse motion is damped too (the same
/// value of X_uu gives the paper's result for u >= 0). The cross terms X_vv v^2, X_rr r^2,
/// Z_ww w^2, Z_|w| |w| (and M's) are kept exactly as the paper writes them.
///
/// Validation: the coefficients of a DOF on its own velocity (X_u, X_uu, Y_v, Y_v|v|, Z_w,
/// Z_w|w|, K_p, K_p|p|, M_q, M_q|q|, N_r, N_r|r|) must be >= 0: with all cross terms zero the
/// damping is then passive, nu^T d(nu) >= 0. Cross-coupling coefficients have no sign rule
/// (their sign depends on the hull), only finiteness.
template <class Scalar>
struct Damping {
  // Surge [N s/m], [N s^2/m^2], [N s^2 / rad^2], [N s^2/(m rad)]
  Scalar X_u{0};   ///< X_u: d_X += X_u u, force [N] (direct, >= 0)
  Scalar X_uu{0};  ///< X_uu: d_X += X_uu u|u|, force [N] (direct, >= 0)
  Scalar X_vv{0};  ///< X_vv: d_X += X_vv v^2, force [N]
  Scalar X_rr{0};  ///< X_rr: d_X += X_rr r^2, force [N]
  Scalar X_vr{0};  ///< X_vr: d_X += X_vr v r, force [N]
  // Sway
  Scalar Y_v{0};       ///< Y_v: d_Y += Y_v v, force [N] (direct, >= 0)
  Scalar Y_r{0};       ///< Y_r: d_Y += Y_r r, force [N]
  Scalar Y_v_absv{0};  ///< Y_v_absv: d_Y += Y_v_absv v|v|, force [N] (direct, >= 0)
  Scalar Y_r_absr{0};  ///< Y_r_absr: d_Y += Y_r_absr r|r|, force [N]
  Scalar Y_v_absr{0};  ///< Y_v_absr: d_Y += Y_v_absr v|r|, force [N]
  // Heave
  Scalar Z_w{0};       ///< Z_w: d_Z += Z_w w, force [N] (direct, >= 0)
  Scalar Z_absw{0};    ///< Z_absw: d_Z += Z_absw |w|, force [N]
  Scalar Z_q{0};       ///< Z_q: d_Z += Z_q q, force [N]
  Scalar Z_w_absw{0};  ///< Z_w_absw: d_Z += Z_w_absw w|w|, force [N] (direct, >= 0)
  Scalar Z_ww{0};      ///< Z_ww: d_Z += Z_ww w^2, force [N]
  Scalar Z_w_absq{0};  ///< Z_w_absq: d_Z += Z_w_absq w|q|, force [N]
  Scalar Z_q_absq{0};  ///< Z_q_absq: d_Z += Z_q_absq q|q|, force [N]
  // Roll [N m s/rad], [N m s^2/rad^2]
  Scalar K_p{0};       ///< K_p: d_K += K_p p, moment [N m] (direct, >= 0)
  Scalar K_p_absp{0};  ///< K_p_absp: d_K += K_p_absp p|p|, moment [N m] (direct, >= 0)
  // Pitch
  Scalar M_w{0};       ///< M_w: d_M += M_w w, moment [N m]
  Scalar M_absw{0};    ///< M_absw: d_M += M_absw |w|, moment [N m]
  Scalar M_q{0};       ///< M_q: d_M += M_q q, moment [N m] (direct, >= 0)
  Scalar M_w_absw{0};  ///< M_w_absw: d_M += M_w_absw w|w|, moment [N m]
  Scalar M_ww{0};      ///< M_ww: d_M += M_ww w^2, moment [N m]
  Scalar M_w_absq{0};  ///< M_w_absq: d_M += M_w_absq w|q|, moment [N m]
  Scalar M_q_absq{0};  ///< M_q_absq: d_M += M_q_absq q|q|, moment [N m] (direct, >= 0)
  // Yaw
  Scalar N_v{0};       ///< N_v: d_N += N_v v, moment [N m]
  Scalar N_r{0};       ///< N_r: d_N += N_r r, moment [N m] (direct, >= 0)
  Scalar N_v_absv{0};  ///< N_v_absv: d_N += N_v_absv v|v|, moment [N m]
  Scalar N_r_absr{0};  ///< N_r_absr: d_N += N_r_absr r|r|, moment [N m] (direct, >= 0)
  Scalar N_v_absr{0};  ///< N_v_absr: d_N += N_v_absr v|r|, moment [N m]
  // Lift-type (speed-proportional) and cross-coupling terms (Fossen, Prestero), sign rule above
  Scalar X_ww{0};  ///< X_ww: d_X += X_ww w^2, force [N]
  Scalar X_qq{0};  ///< X_qq: d_X += X_qq q^2, force [N]
  Scalar X_wq{0};  ///< X_wq: d_X += X_wq w q, force [N]
  Scalar Y_uv{0};  ///< Y_uv: d_Y += Y_uv u v, force [N]
  Scalar Y_ur{0};  ///< Y_ur: d_Y += Y_ur u r, force [N]
  Scalar Y_wp{0};  ///< Y_wp: d_Y += Y_wp w p, force [N]
  Scalar Y_pq{0};  ///< Y_pq: d_Y += Y_pq p q, force [N]
  Scalar Z_uw{0};  ///< Z_uw: d_Z += Z_uw u w, force [N]
  Scalar Z_uq{0};  ///< Z_uq: d_Z += Z_uq u q, force [N]
  Scalar Z_vp{0};  ///< Z_vp: d_Z += Z_vp v p, force [N]
  Scalar Z_rp{0};  ///< Z_rp: d_Z += Z_rp r p, force [N]
  Scalar M_uw{0};  ///< M_uw: d_M += M_uw u w, moment [N m]
  Scalar M_uq{0};  ///< M_uq: d_M += M_uq u q, moment [N m]
  Scalar M_vp{0};  ///< M_vp: d_M += M_vp v p, moment [N m]
  Scalar M_rp{0};  ///< M_rp: d_M += M_rp r p, moment [N m]
  Scalar N_uv{0};  ///< N_uv: d_N += N_uv u v, moment [N m]
  Scalar N_ur{0};  ///< N_ur: d_N += N_ur u r, moment [N m]
  Scalar N_wp{0};  ///< N_wp: d_N += N_wp w p, moment [N m]
  Scalar N_pq{0};  ///< N_pq: d_N += N_pq p q, moment [N m]

  /// @brief The damping term d(nu_r) = D(nu_r) nu_r [N, N m], as it stands on the left-hand
  /// side of Fossen's equation (M nu_dot + ... + d(nu_r) + g(eta) = tau); the load on the body
  /// is load(nu_r) = -term(nu_r) (docs/theory.md section 1, "Loads and terms").
  /// @param nu velocity relative to the water nu_r = [u v w p q r], body frame [m/s, rad/s]
  [[nodiscard]] Vector6<Scalar> term(const Vector6<Scalar>& nu) const {
    Vector6<Scalar> d;
    d << term_row<0x3Fu, 0>(nu), term_row<0x3Fu, 1>(nu), term_row<0x3Fu, 2>(nu),
        term_row<0x3Fu, 3>(nu), term_row<0x3Fu, 4>(nu), term_row<0x3Fu, 5>(nu);
    return d;
  }
  /// @brief The damping load on the body -d(nu_r) [N, N m], body frame: it enters
  /// M nu_dot = sum of loads with a plus sign; with the direct coefficients alone it opposes
  /// the motion (nu_r . load <= 0).
  /// @param nu velocity relative to the water nu_r, body frame [m/s, rad/s]
  [[nodiscard]] Vector6<Scalar> load(const Vector6<Scalar>& nu) const { return -term(nu); }
  /// @brief Deprecated name of term(): the damping term d(nu_r), NOT the load on the body.
  [[deprecated(
      "Damping::force is the damping term d(nu), not the load: use term(nu) (or "
      "load(nu) = -term(nu))")]] [[nodiscard]] Vector6<Scalar>
  force(const Vector6<Scalar>& nu) const {
    return term(nu);
  }

  /// @brief Row `Row` of the damping term d(nu) when the components of nu outside the bit mask
  /// `NonZero` (bit i: nu(i) may be non-zero) are known to be zero: the terms they multiply are
  /// dropped at compile time. `term()` is `term_row<0x3F, i>` for every row (one source of
  /// truth). The models use it for the rows of their active DOFs (inactive velocities are held
  /// at zero). `Extended = false` drops the lift-type and cross terms added to Fossen's /
  /// Prestero's set (X_ww .. N_pq) at compile time: the models use it when they are all zero
  /// (has_extended_terms()), so that the paper's vehicles pay nothing for them.
  template <unsigned NonZero, int Row, bool Extended = true>
  [[nodiscard]] Scalar term_row(const Vector6<Scalar>& nu) const {
    using std::abs;
    static_assert(Row >= 0 && Row < 6, "Row is an index into [X Y Z K M N]");
    constexpr bool U = NonZero & 1u, V = NonZero & 2u, W = NonZero & 4u, P = NonZero & 8u,
                   Q = NonZero & 16u, R = NonZero & 32u;
    const Scalar u = nu(0), v = nu(1), w = nu(2), p = nu(3), q = nu(4), r = nu(5);
    Scalar d(0);
    if constexpr (Row == 0) {
      if constexpr (U) d += X_u * u + X_uu * u * abs(u);
      if constexpr (V) d += X_vv * v * v;
      if constexpr (R) d += X_rr * r * r;
      if constexpr (V && R) d += X_vr * v * r;
      if constexpr (Extended && W) d += X_ww * w * w;
      if constexpr (Extended && Q) d += X_qq * q * q;
      if constexpr (Extended && W && Q) d += X_wq * w * q;
    } else if constexpr (Row == 1 || Row == 5) {
      const Scalar& c_v = Row == 1 ? Y_v : N_v;
      const Scalar& c_r = Row == 1 ? Y_r : N_r;
      const Scalar& c_vv = Row == 1 ? Y_v_absv : N_v_absv;
      const Scalar& c_rr = Row == 1 ? Y_r_absr : N_r_absr;
      const Scalar& c_vr = Row == 1 ? Y_v_absr : N_v_absr;
      if constexpr (V) d += c_v * v + c_vv * v * abs(v);
      if constexpr (R) d += c_r * r + c_rr * r * abs(r);
      if constexpr (V && R) d += c_vr * v * abs(r);
      if constexpr (Extended && U && V) d += (Row == 1 ? Y_uv : N_uv) * u * v;
      if constexpr (Extended && U && R) d += (Row == 1 ? Y_ur : N_ur) * u * r;
      if constexpr (Extended && W && P) d += (Row == 1 ? Y_wp : N_wp) * w * p;
      if constexpr (Extended && P && Q) d += (Row == 1 ? Y_pq : N_pq) * p * q;
    } else if constexpr (Row == 2 || Row == 4) {
      const Scalar& c_w = Row == 2 ? Z_w : M_w;
      const Scalar& c_aw = Row == 2 ? Z_absw : M_absw;
      const Scalar& c_q = Row == 2 ? Z_q : M_q;
      const Scalar& c_ww = Row == 2 ? Z_w_absw : M_w_absw;
      const Scalar& c_w2 = Row == 2 ? Z_ww : M_ww;
      const Scalar& c_wq = Row == 2 ? Z_w_absq : M_w_absq;
      const Scalar& c_qq = Row == 2 ? Z_q_absq : M_q_absq;
      if constexpr (W) {
        const Scalar aw = abs(w);
        d += c_w * w + c_aw * aw + c_ww * w * aw + c_w2 * w * w;
      }
      if constexpr (Q) d += c_q * q + c_qq * q * abs(q);
      if constexpr (W && Q) d += c_wq * w * abs(q);
      if constexpr (Extended && U && W) d += (Row == 2 ? Z_uw : M_uw) * u * w;
      if constexpr (Extended && U && Q) d += (Row == 2 ? Z_uq : M_uq) * u * q;
      if constexpr (Extended && V && P) d += (Row == 2 ? Z_vp : M_vp) * v * p;
      if constexpr (Extended && R && P) d += (Row == 2 ? Z_rp : M_rp) * r * p;
    } else {
      if constexpr (P) d += K_p * p + K_p_absp * p * abs(p);
    }
    (void)u;
    (void)v;
    (void)w;
    (void)p;
    (void)q;
    (void)r;
    return d;
  }
  /// @brief Deprecated name of term_row(): a row of the damping term d(nu), not of the load.
  template <unsigned NonZero, int Row, bool Extended = true>
  [[deprecated(
      "Damping::force_row is a row of the damping term d(nu): use term_row")]] [[nodiscard]] Scalar
  force_row(const Vector6<Scalar>& nu) const {
    return term_row<NonZero, Row, Extended>(nu);
  }

  /// @brief Sets a coefficient by its name ("X_uu", "Y_v|v|", "Z_|w|", "M_q|q|", "Y_uv", ...;
  /// also accepted: "X_u|u|" for X_uu, "K_pp" for K_p|p|) and returns *this; validates the result.
  /// @throws invalid_parameter for an unknown name (the message lists the valid ones) or a
  /// value breaking the sign rule. On an error *this is left unchanged.
  Damping& set(std::string_view name, const Scalar& value) {
    Damping copy = *this;
    Scalar* slot = copy.find(name);
    if (!slot) throw unknown(name);
    *slot = value;
    copy.validate();
    *this = copy;
    return *this;
  }
  /// @brief The coefficient with the given paper name. @throws invalid_parameter if unknown.
  [[nodiscard]] Scalar get(std::string_view name) const {
    const Scalar* slot = const_cast<Damping*>(this)->find(name);
    if (!slot) throw unknown(name);
    return *slot;
  }

  /// @brief True if any of the lift-type and cross terms X_ww .. N_pq is non-zero.
  [[nodiscard]] bool has_extended_terms() const {
    for (const Scalar* c : {&X_ww, &X_qq, &X_wq, &Y_uv, &Y_ur, &Y_wp, &Y_pq, &Z_uw, &Z_uq, &Z_vp,
                            &Z_rp, &M_uw, &M_uq, &M_vp, &M_rp, &N_uv, &N_ur, &N_wp, &N_pq})
      if (detail::value_of(*c) != 0.0) return true;
    return false;
  }

  /// @brief Checks finiteness of all and non-negativity of the direct (own-DOF) coefficients.
  void validate() const {
    for (const auto& e : table()) detail::require_finite(this->*(e.member), e.name);
    for (const auto& e : table())
      if (e.direct) detail::require_non_negative(this->*(e.member), e.name);
  }

  /// @brief The same coefficients in another scalar type.
  template <class Other>
  [[nodiscard]] Damping<Other> cast() const {
    Damping<Other> o;
    const auto& src = table();
    const auto& dst = Damping<Other>::table();
    for (std::size_t i = 0; i < src.size(); ++i) o.*(dst[i].member) = Other(this->*(src[i].member));
    return o;
  }

  /// One entry of the name table: paper name, member, whether it is a direct (own-DOF) term.
  struct Entry {
    std::string_view name;    ///< the paper's name ("Y_v|v|")
    Scalar Damping::*member;  ///< the member it names
    bool direct;              ///< a DOF on its own velocity: must be >= 0
  };
  /// @brief Every coefficient with its paper name.
  static const std::array<Entry, 50>& table() {
    static const std::array<Entry, 50> t{{
        {"X_u", &Damping::X_u, true},          {"X_uu", &Damping::X_uu, true},
        {"X_vv", &Damping::X_vv, false},       {"X_rr", &Damping::X_rr, false},
        {"X_vr", &Damping::X_vr, false},       {"Y_v", &Damping::Y_v, true},
        {"Y_r", &Damping::Y_r, false},         {"Y_v|v|", &Damping::Y_v_absv, true},
        {"Y_r|r|", &Damping::Y_r_absr, false}, {"Y_v|r|", &Damping::Y_v_absr, false},
        {"Z_w", &Damping::Z_w, true},          {"Z_|w|", &Damping::Z_absw, false},
        {"Z_q", &Damping::Z_q, false},         {"Z_w|w|", &Damping::Z_w_absw, true},
        {"Z_ww", &Damping::Z_ww, false},       {"Z_w|q|", &Damping::Z_w_absq, false},
        {"Z_q|q|", &Damping::Z_q_absq, false}, {"K_p", &Damping::K_p, true},
        {"K_p|p|", &Damping::K_p_absp, true},  {"M_w", &Damping::M_w, false},
        {"M_|w|", &Damping::M_absw, false},    {"M_q", &Damping::M_q, true},
        {"M_w|w|", &Damping::M_w_absw, false}, {"M_ww", &Damping::M_ww, false},
        {"M_w|q|", &Damping::M_w_absq, false}, {"M_q|q|", &Damping::M_q_absq, true},
        {"N_v", &Damping::N_v, false},         {"N_r", &Damping::N_r, true},
        {"N_v|v|", &Damping::N_v_absv, false}, {"N_r|r|", &Damping::N_r_absr, true},
        {"N_v|r|", &Damping::N_v_absr, false}, {"X_ww", &Damping::X_ww, false},
        {"X_qq", &Damping::X_qq, false},       {"X_wq", &Damping::X_wq, false},
        {"Y_uv", &Damping::Y_uv, false},       {"Y_ur", &Damping::Y_ur, false},
        {"Y_wp", &Damping::Y_wp, false},       {"Y_pq", &Damping::Y_pq, false},
        {"Z_uw", &Damping::Z_uw, false},       {"Z_uq", &Damping::Z_uq, false},
        {"Z_vp", &Damping::Z_vp, false},       {"Z_rp", &Damping::Z_rp, false},
        {"M_uw", &Damping::M_uw, false},       {"M_uq", &Damping::M_uq, false},
        {"M_vp", &Damping::M_vp, false},       {"M_rp", &Damping::M_rp, false},
        {"N_uv", &Damping::N_uv, false},       {"N_ur", &Damping::N_ur, false},
        {"N_wp", &Damping::N_wp, false},       {"N_pq", &Damping::N_pq, false},
    }};
    return t;
  }

 private:
  static invalid_parameter unknown(std::string_view name) {
    std::string valid;
    for (const auto& e : table()) {
      if (!valid.empty()) valid += ", ";
      valid += e.name;
    }
    return invalid_parameter(name,
                             "is not a damping coefficient (of Eq. (3)/(8) or a lift-type term); "
                             "valid names: " +
                                 valid + " (aliases: X_u|u| = X_uu, K_pp = K_p|p|)");
  }
  Scalar* find(std::string_view name) {
    if (name == "X_u|u|") name = "X_uu";
    if (name == "K_pp") name = "K_p|p|";
    for (const auto& e : table())
      if (e.name == name) return &(this->*(e.member));
    return nullptr;
  }
};

}  // namespace lumbricus
