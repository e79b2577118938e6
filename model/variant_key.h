// A BRDF variant: one value per axis, printed as a canonical, stable key such as
//   ndf=ggx,remap=squared,clamp=lecture,g=schlick-ggx-direct,denom=max-ndotv-ndotl,...
// Parsing then printing gives the same string. Values that take a number carry it
// after a colon ("clamp=perceptual:0.045").
#pragma once
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/syntax.h"

namespace brdfgen {

// dclamp, vclamp, multiscatter and ndotl come last and may be left out of a key: an absent one
// takes its default (none; ndotl: saturate), and str() prints them only when they are not at it,
// so every key written before they existed parses and prints as it did.
enum class Axis {
  ndf,
  remap,
  clamp,
  g,
  denom,
  ndotv,
  fresnel,
  f90,
  diffuse,
  split,
  dclamp,
  vclamp,
  multiscatter,
  ndotl
};
constexpr size_t kAxisCount = 14;

struct AxisInfo {
  Axis axis;
  std::string_view name;               // as in keys: "ndf"
  std::string_view family;             // template folder: "ndf", "geometry", ...
  std::string_view title;              // for `list`
  std::string_view omittedValue = {};  // the value an absent axis takes ("" = the axis is required)
};
const std::array<AxisInfo, kAxisCount>& axes();
const AxisInfo& info(Axis);
std::optional<Axis> parseAxis(std::string_view name);

// The values an axis accepts, in table order (from model/terms.def).
const std::vector<std::string>& axisValues(Axis);

struct AxisValue {
  std::string value;            // "perceptual"
  std::optional<double> param;  // 0.045
  bool operator==(const AxisValue&) const = default;
};

class VariantKey {
 public:
  // Throws UserError on an unknown axis or value (listing the accepted ones), a missing
  // or repeated axis, or a malformed parameter. Does not check validity: see invalidReason.
  static VariantKey parse(std::string_view text);
  std::string str() const;

  const AxisValue& operator[](Axis a) const { return values_[static_cast<size_t>(a)]; }
  AxisValue& operator[](Axis a) { return values_[static_cast<size_t>(a)]; }
  bool is(Axis a, std::string_view value) const { return (*this)[a].value == value; }
  bool operator==(const VariantKey&) const = default;

 private:
  std::array<AxisValue, kAxisCount> values_;
};

// ---- derived parameters ---------------------------------------------------------------
// clamp=auto takes no number from the user: its minimum perceptual roughness is derived
// for the key's NDF and remap and for the target precision (model/auto_clamp.cpp). A parsed
// key carries no number for it; resolvedFor fills it in. str() never prints a derived
// number, so a resolved key prints (and reparses) as the key the user wrote.
bool hasDerivedParam(Axis axis, std::string_view value);
// True when no value of the key still waits for its derived number.
bool isResolved(const VariantKey& key);
// The key with every derived number filled in for `precision` (other keys unchanged).
// The emitter and the reference must both see the resolved key.
VariantKey resolvedFor(const VariantKey& key, Precision precision);
// clamp=auto's criterion at one roughness r (a value of `precision`'s format): the key's D
// (its NDF and remap, no dclamp) is finite at every probed n.h and nonzero at the peak when
// every operation rounds to nearest and subnormals flush to zero. resolvedFor picks the
// smallest r at which it holds (and at every probed r above).
bool autoClampHolds(const VariantKey& key, Precision precision, double r);
// Comment lines (without "// ") explaining each derived number of a resolved key: the
// value, and why. Empty when the key has none.
std::vector<std::string> derivationNotes(const VariantKey& resolved, Precision precision);

// Why a key is not a meaningful BRDF, or nullopt when it is valid.
std::optional<std::string> invalidReason(const VariantKey& key);
// Throws UserError with the reason when the key is invalid.
void requireValid(const VariantKey& key);

// Every valid key, with parameterized values at their default parameter, in a deterministic
// order (odometer over the axes in table order, last axis fastest). The space has millions of
// keys: visit them (forEachValidKey) or index them (validKeyAt) rather than hold them all;
// allValidKeys() holds them all (about 0.6 kB a key).
void forEachValidKey(const std::function<void(const VariantKey&)>& visit);
// The same order as value indices (axes() order; each index into axisValues), with no key built.
using ValueIndices = std::array<uint8_t, kAxisCount>;
void forEachValidCode(const std::function<void(const ValueIndices&)>& visit);
VariantKey validKeyAt(size_t index);  // the index-th key of that order; throws std::out_of_range past it
size_t countValidKeys();
// A digest of the key space's definition (axes, values, default numbers, each group's valid
// tuples): equal for two builds exactly when they enumerate the same keys in the same order.
uint64_t keySpaceDigest();
std::vector<VariantKey> allValidKeys();
// Every combination of every axis value judged by invalidReason (slow: ~10^8 combinations)
// against the grouped enumeration: nullopt when they are the same set, else the first key on
// which they differ (VariantKey.GroupsAreIndependent).
std::optional<std::string> groupedEnumerationMismatch();

// The key with one axis set to another value, with that value's default number if it takes
// one (the other axes keep theirs); nullopt when that key is invalid or the value needs a
// number of its own. The one-axis neighbours of explain and identify.
std::optional<VariantKey> withAxisValue(const VariantKey& key, Axis axis, const std::string& value);

// A number printed the shortest way that reads back to the same double.
std::string formatNumber(double v);

}  // namespace brdfgen
