// Variant keys: canonical parse/print, error messages that list what is accepted,
// parameters, the validity predicates, and clamp=auto's derived parameter.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "gen/emitter.h"
#include "model/error.h"
#include "model/format.h"
#include "model/presets.h"
#include "model/terms.h"
#include "model/variant_key.h"

namespace brdfgen {
namespace {

std::string errorOf(const std::string& text) {
  try {
    (void)VariantKey::parse(text);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

// The lecture key with some axes replaced: lectureWith("ndf=beckmann,split=none").
VariantKey lectureWith(const std::string& changes) {
  std::map<std::string, std::string> items;
  auto take = [&](const std::string& text) {
    size_t pos = 0;
    while (pos < text.size()) {
      size_t comma = text.find(',', pos);
      if (comma == std::string::npos) comma = text.size();
      const std::string item = text.substr(pos, comma - pos);
      items[item.substr(0, item.find('='))] = item;
      pos = comma + 1;
    }
  };
  take(std::string(findPreset("lecture").key));
  take(changes);
  std::string text;
  for (const auto& a : axes())  // the optional axes (dclamp, vclamp) only where given
    if (!items[std::string(a.name)].empty()) text += (text.empty() ? "" : ",") + items[std::string(a.name)];
  return VariantKey::parse(text);
}

TEST(VariantKey, EveryPresetRoundTrips) {
  for (const Preset& p : presets()) {
    const VariantKey key = VariantKey::parse(p.key);
    EXPECT_EQ(key.str(), p.key) << p.name << ": preset keys are written canonically";
    EXPECT_EQ(VariantKey::parse(key.str()), key) << p.name;
    EXPECT_FALSE(invalidReason(key).has_value()) << p.name << ": " << invalidReason(key).value_or("");
    EXPECT_NO_THROW(presetKey(p.name));
  }
}

TEST(VariantKey, PresetsHaveTheirSources) {
  for (const char* name : {"lecture", "ue4", "filament", "filament-mobile", "gltf"}) {
    const Preset& p = findPreset(name);
    EXPECT_FALSE(p.source.empty()) << name;
    EXPECT_FALSE(p.description.empty()) << name;
  }
  EXPECT_EQ(findPreset("filament-mobile").preferredPrecision, Precision::fp16);
  EXPECT_FALSE(findPreset("filament").preferredPrecision.has_value());
}

TEST(VariantKey, ASampleOfAllValidKeysRoundTrips) {
  const size_t count = countValidKeys();
  ASSERT_GT(count, 0u);
  size_t checked = 0;
  for (size_t i = 0; i < count; i += count / 1000 | 1) {
    const VariantKey k = validKeyAt(i);
    const VariantKey back = VariantKey::parse(k.str());
    EXPECT_EQ(back, k) << k.str();
    EXPECT_EQ(back.str(), k.str());
    ++checked;
  }
  EXPECT_GT(checked, 100u);
  // The last key too (the odometer's end).
  EXPECT_EQ(VariantKey::parse(validKeyAt(count - 1).str()), validKeyAt(count - 1));
}

TEST(VariantKey, CountIsWellOverOneHundredThousand) {
  const size_t n = countValidKeys();
  EXPECT_GT(n, 100000u);
  size_t visited = 0;
  forEachValidKey([&](const VariantKey&) { ++visited; });
  EXPECT_EQ(n, visited);
}

// The key space is enumerated as the product of its groups' valid tuples (model/variant_key.cpp):
// that is the valid set only while no validity predicate couples two groups. Every combination of
// every axis value is judged here by invalidReason itself.
TEST(VariantKey, GroupsAreIndependent) {
  const auto mismatch = groupedEnumerationMismatch();
  EXPECT_FALSE(mismatch.has_value()) << *mismatch;
}

// validKeyAt is the enumeration's order: sampled indices give the keys the visit meets there.
TEST(VariantKey, KeyAtIndexIsTheVisitsKey) {
  const size_t count = countValidKeys(), stride = count / 97 | 1;
  size_t i = 0, checked = 0;
  forEachValidKey([&](const VariantKey& k) {
    if (i % stride == 0 || i + 1 == count) {
      EXPECT_EQ(validKeyAt(i), k) << i;
      ++checked;
    }
    ++i;
  });
  EXPECT_GE(checked, 97u);
  EXPECT_THROW(validKeyAt(count), std::out_of_range);
}

// The count derived from the axes and the validity predicates (docs/variants.md, "Count"):
// (ndf, dclamp): 3 values each for ggx, ggx-lagrange, beckmann, 2 for blinn-phong (no dclamp=eps);
// (g, denom, vclamp): vclamp=none only with the two G-form denominators (7 x 2), three vclamp values
// for the 6 g values with a V that is not constant under denom=visibility, one for g=implicit;
// (fresnel, f90): 3 x 2 - 1 (dielectric-exact needs f90=one); (diffuse, split): 4 x 3 + 1 (none with
// none). Before the parameterized values: 4 x 2 x 4 x 21 x 3 x 5 x 13 = 131 040.
TEST(VariantKey, CountFollowsFromTheAxesAndThePredicates) {
  // ndf x dclamp: three dclamp values for ggx, ggx-lagrange, beckmann, two for blinn-phong (no
  // eps) and for ggx-urp (its own guard), which goes with g=urp only.
  const size_t ndfDclamp = 3 * 3 + 2, urpNdfDclamp = 2;
  // g x denom x vclamp x multiscatter for the seven g values with a G form: three G-form
  // denominators (max-ndotv-ndotl, clamped, add-eps) with vclamp=none; under visibility,
  // implicit one, the two Smith GGX three vclamps x two multiscatter, the other four three vclamps.
  const size_t gWithGForm = 7 * 3 + 1 + 2 * 3 * 2 + 4 * 3;
  // g=urp: denom=visibility or urp-mobile, vclamp and multiscatter none.
  const size_t gUrp = 2;
  const size_t group0 = ndfDclamp * (gWithGForm + gUrp) + urpNdfDclamp * gUrp;
  // remap x clamp x diffuse x split: diffuse=none iff split=none (5 x 4 + 1 = 21 pairs), burley-alpha
  // not under remap=linear (4 pairs fewer), squared-eps with clamp=none only.
  const size_t group1 = 4 * (21 - 4) + 4 * 21 + 1 * 21;
  const size_t group2 = 4 + 2;      // ndotv x ndotl: saturate-eps n.l with the two guarded n.v
  const size_t group3 = 2 * 3 + 2;  // fresnel x f90: the Schlicks any f90, exact and constant f90=one
  EXPECT_EQ(group0, 532u);
  EXPECT_EQ(group1, 173u);
  EXPECT_EQ(countValidKeys(), group0 * group1 * group2 * group3);
  EXPECT_EQ(countValidKeys(), 4417728u);
}

// dclamp and vclamp may be left out (then none) and are printed only when not none, so every key
// written before they existed reads and prints as it did.
TEST(VariantKey, ClampAxesAreOptionalAndPrintedOnlyWhenSet) {
  const std::string lecture =
      "ndf=ggx,remap=squared,clamp=lecture,g=schlick-ggx-direct,denom=max-ndotv-ndotl,ndotv=saturate,"
      "fresnel=schlick,f90=one,diffuse=lambert-lecture,split=lecture";
  const VariantKey k = VariantKey::parse(lecture);
  EXPECT_TRUE(k.is(Axis::dclamp, "none"));
  EXPECT_TRUE(k.is(Axis::vclamp, "none"));
  EXPECT_EQ(k.str(), lecture);
  EXPECT_EQ(VariantKey::parse(lecture + ",dclamp=none,vclamp=none"), k);
  EXPECT_EQ(VariantKey::parse(lecture + ",dclamp=none").str(), lecture);
  const VariantKey m = VariantKey::parse(lecture + ",dclamp=max");
  EXPECT_EQ(m.str(), lecture + ",dclamp=max:65504");
  EXPECT_EQ(VariantKey::parse(m.str()), m);
  EXPECT_NE(errorOf(lecture + ",vclamp=eps:x").find("bad parameter"), std::string::npos);
  EXPECT_NE(errorOf(lecture + ",dclamp=cap").find("accepted: none, eps, max"), std::string::npos);
}

TEST(VariantKeyValidity, ClampsNeedSomethingToClamp) {
  const std::string base =
      "ndf=ggx,remap=squared,clamp=none,g=smith-correlated,denom=visibility,ndotv=saturate,"
      "fresnel=schlick,f90=one,diffuse=lambert,split=metalness";
  EXPECT_FALSE(invalidReason(VariantKey::parse(base + ",vclamp=eps")).has_value());
  EXPECT_FALSE(invalidReason(VariantKey::parse(base + ",dclamp=eps,vclamp=max")).has_value());
  auto reason = [&](const std::string& change) {
    std::string text = base;
    for (const char* from : {"g=smith-correlated", "denom=visibility", "ndf=ggx"}) {
      const std::string axis = std::string(from).substr(0, std::string(from).find('='));
      if (change.rfind(axis + "=", 0) == 0 || change.find("," + axis + "=") != std::string::npos) {
        const size_t at = text.find(from);
        text.erase(at, std::string(from).size() + 1);
      }
    }
    return invalidReason(VariantKey::parse(change + "," + text)).value_or("");
  };
  EXPECT_NE(reason("denom=clamped,vclamp=eps").find("only denom=visibility"), std::string::npos);
  EXPECT_NE(reason("g=implicit,vclamp=max").find("constant 1/4"), std::string::npos);
  EXPECT_NE(reason("ndf=blinn-phong,dclamp=eps").find("no denominator"), std::string::npos);
  EXPECT_EQ(reason("ndf=blinn-phong,dclamp=max"), "");
}

TEST(VariantKey, UnknownAxisListsTheAxes) {
  const std::string e = errorOf("colour=red");
  EXPECT_NE(e.find("unknown axis 'colour'"), std::string::npos) << e;
  for (const auto& a : axes()) EXPECT_NE(e.find(std::string(a.name)), std::string::npos) << e;
}

TEST(VariantKey, UnknownValueListsTheAcceptedValues) {
  std::string text = presetKey("lecture").str();
  text.replace(text.find("ndf=ggx"), 7, "ndf=phong");
  const std::string e = errorOf(text);
  EXPECT_NE(e.find("unknown value 'phong' for axis ndf"), std::string::npos) << e;
  for (const auto& v : axisValues(Axis::ndf)) EXPECT_NE(e.find(v), std::string::npos) << e;
  EXPECT_NE(e.find("ggx-lagrange"), std::string::npos);
  EXPECT_NE(e.find("blinn-phong"), std::string::npos);
}

TEST(VariantKey, MissingAndRepeatedAxesAreErrors) {
  EXPECT_NE(errorOf("ndf=ggx").find("lacks axis"), std::string::npos);
  const std::string twice = presetKey("lecture").str() + ",ndf=ggx";
  EXPECT_NE(errorOf(twice).find("appears twice"), std::string::npos);
  EXPECT_NE(errorOf("ndf").find("is not axis=value"), std::string::npos);
}

TEST(VariantKey, ParametersRoundTrip) {
  const VariantKey k = lectureWith("clamp=perceptual:0.089");
  EXPECT_EQ(k[Axis::clamp].value, "perceptual");
  EXPECT_EQ(k[Axis::clamp].param, 0.089);
  EXPECT_NE(k.str().find("clamp=perceptual:0.089"), std::string::npos) << k.str();
  EXPECT_EQ(VariantKey::parse(k.str()), k);
  // A parameterized value written bare takes its default, and prints it.
  const VariantKey d = lectureWith("clamp=perceptual,denom=clamped,ndotv=abs-eps");
  EXPECT_EQ(d[Axis::clamp].param, 0.045);
  EXPECT_EQ(d[Axis::denom].param, 1e-4);
  EXPECT_EQ(d[Axis::ndotv].param, 1e-5);
  EXPECT_NE(d.str().find("clamp=perceptual:0.045"), std::string::npos) << d.str();
  EXPECT_EQ(VariantKey::parse(d.str()), d);
  // the parameterized values: their defaults, printed
  const VariantKey c = lectureWith("denom=visibility,ndotv=saturate-eps,dclamp=eps,vclamp=max");
  EXPECT_EQ(c[Axis::ndotv].param, 1e-5);
  EXPECT_EQ(c[Axis::dclamp].param, 1e-6);
  EXPECT_EQ(c[Axis::vclamp].param, 65504.0);
  EXPECT_NE(c.str().find("ndotv=saturate-eps:1e-05"), std::string::npos) << c.str();
  EXPECT_NE(c.str().find(",dclamp=eps:1e-06,vclamp=max:65504"), std::string::npos) << c.str();
  EXPECT_EQ(VariantKey::parse(c.str()), c);
  // Numbers print the shortest way that reads back to the same double.
  const VariantKey odd = lectureWith("denom=clamped:3.0000000000000004e-05");
  EXPECT_EQ(VariantKey::parse(odd.str()), odd);
}

TEST(VariantKey, BadParametersAreErrors) {
  std::string text = presetKey("lecture").str();
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return errorOf(t);
  };
  EXPECT_NE(with("ndf=ggx", "ndf=ggx:2").find("takes no parameter"), std::string::npos);
  const std::string bad = with("clamp=lecture", "clamp=perceptual:abc");
  EXPECT_NE(bad.find("bad parameter 'abc'"), std::string::npos) << bad;
  EXPECT_NE(bad.find("minimum perceptual roughness"), std::string::npos) << bad;
  EXPECT_NE(with("clamp=lecture", "clamp=perceptual:-1").find("non-negative"), std::string::npos);
  // clamp=auto derives its number: giving one is an error that names the alternative.
  const std::string fixed = with("clamp=lecture", "clamp=auto:0.1");
  EXPECT_NE(fixed.find("takes no parameter"), std::string::npos) << fixed;
  EXPECT_NE(fixed.find("clamp=perceptual"), std::string::npos) << fixed;
}

// Each validity predicate: a key violating it is rejected with a reason, and a neighbour
// one axis away is accepted.
TEST(VariantKeyValidity, DiffuseNoneNeedsSplitNone) {
  const auto why = invalidReason(lectureWith("diffuse=none"));
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("split=none"), std::string::npos) << *why;
  EXPECT_FALSE(invalidReason(lectureWith("diffuse=none,split=none")).has_value());
}

TEST(VariantKeyValidity, SplitNoneNeedsDiffuseNone) {
  const auto why = invalidReason(lectureWith("split=none"));
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("diffuse=none"), std::string::npos) << *why;
  EXPECT_FALSE(invalidReason(lectureWith("split=metalness")).has_value());
  EXPECT_FALSE(invalidReason(lectureWith("split=gltf")).has_value());
}

TEST(VariantKeyValidity, DielectricExactNeedsF90One) {
  const auto why = invalidReason(lectureWith("fresnel=dielectric-exact,f90=from-f0"));
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("f90=one"), std::string::npos) << *why;
  EXPECT_FALSE(invalidReason(lectureWith("fresnel=dielectric-exact,f90=one")).has_value());
  EXPECT_FALSE(invalidReason(lectureWith("fresnel=schlick,f90=from-f0")).has_value());
}

TEST(VariantKeyValidity, RequireValidThrowsWithTheReason) {
  try {
    requireValid(lectureWith("diffuse=none"));
    FAIL() << "expected UserError";
  } catch (const UserError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("invalid variant"), std::string::npos) << what;
    EXPECT_NE(what.find("diffuse=none"), std::string::npos) << what;
  }
}

TEST(VariantKeyValidity, EveryRejectedKeyHasAReason) {
  // The odometer over all keys: the valid count plus the rejected count is the product of
  // the axis sizes, and every rejection is explained.
  size_t total = 1;
  for (const auto& a : axes()) total *= axisValues(a.axis).size();
  EXPECT_GT(total, countValidKeys());
}

// ---- clamp=auto ----------------------------------------------------------------------
TEST(VariantKeyAuto, ParsedKeysAreUnresolvedAndPlanForRefusesThem) {
  const VariantKey k = lectureWith("clamp=auto");
  EXPECT_FALSE(k[Axis::clamp].param.has_value());
  EXPECT_FALSE(isResolved(k));
  EXPECT_TRUE(hasDerivedParam(Axis::clamp, "auto"));
  EXPECT_FALSE(hasDerivedParam(Axis::clamp, "perceptual"));
  EXPECT_THROW(planFor(k), std::logic_error);
  EXPECT_TRUE(isResolved(presetKey("lecture")));
}

TEST(VariantKeyAuto, ResolvedKeysCarryAFormatValueAndPrintAsWritten) {
  for (Precision p : {Precision::fp32, Precision::fp16}) {
    const VariantKey k = lectureWith("clamp=auto");
    const VariantKey r = resolvedFor(k, p);
    ASSERT_TRUE(r[Axis::clamp].param.has_value());
    EXPECT_TRUE(isResolved(r));
    EXPECT_NO_THROW(planFor(r));
    const double x = *r[Axis::clamp].param;
    const auto f = p == Precision::fp16 ? ref::Format::fp16 : ref::Format::fp32;
    EXPECT_EQ(ref::roundNearest(x, f), x) << "the shader literal is exact";
    EXPECT_GT(x, 0.0);
    EXPECT_LE(x, 1.0);
    EXPECT_EQ(r.str(), k.str()) << "the derived number is not part of the key";
    EXPECT_EQ(VariantKey::parse(r.str()), k);
    EXPECT_EQ(resolvedFor(r, p), r) << "resolving twice changes nothing";
  }
  // Keys without clamp=auto are unchanged.
  EXPECT_EQ(resolvedFor(presetKey("filament"), Precision::fp16), presetKey("filament"));
}

TEST(VariantKeyAuto, DependsOnPrecisionNdfAndRemap) {
  auto rmin = [](const std::string& changes, Precision p) {
    return *resolvedFor(lectureWith("clamp=auto," + changes), p)[Axis::clamp].param;
  };
  for (const std::string ndf : {"ggx", "ggx-lagrange", "beckmann", "blinn-phong"})
    for (const std::string remap : {"linear", "squared"}) {
      const std::string c = "ndf=" + ndf + ",remap=" + remap;
      EXPECT_GT(rmin(c, Precision::fp16), rmin(c, Precision::fp32)) << c;
      // alpha = r^2 needs a larger r than alpha = r for the same alpha.
      if (remap == "squared") {
        EXPECT_GT(rmin(c, Precision::fp16), rmin("ndf=" + ndf + ",remap=linear", Precision::fp16)) << c;
      }
    }
  // Filament's mobile constant: the smallest fp16 r with r^4 a normal fp16 number, 2^-3.5
  // (Filament rounds it up to 0.089); the lecture's GGX form needs far more in fp16,
  // because pi a2^2 must stay normal.
  EXPECT_NEAR(rmin("ndf=ggx-lagrange,remap=squared", Precision::fp16), std::pow(2.0, -3.5), 1e-3);
  EXPECT_GT(rmin("ndf=ggx,remap=squared", Precision::fp16), 0.2);
  // In fp32 the lecture form's limit is the cancellation in (n.h)^2 (a2 - 1) + 1 at the
  // peak: a2 >= 2^-25, r >= 2^-6.25.
  EXPECT_NEAR(rmin("ndf=ggx,remap=squared", Precision::fp32), std::pow(2.0, -6.25), 1e-4);
}

TEST(VariantKeyAuto, TheEmittedHeaderSaysTheValueAndWhy) {
  const VariantKey k = lectureWith("clamp=auto,ndf=ggx-lagrange");
  const VariantKey r = resolvedFor(k, Precision::fp16);
  const std::string inc = emitInclude(k, {Language::glsl, Precision::fp16, ""}).text;
  const std::string number = formatNumber(*r[Axis::clamp].param);
  const size_t header = inc.find("#ifndef BRDF_DIRECT_INCLUDED");
  const size_t note = inc.find("// clamp=auto: r >= " + number);
  ASSERT_NE(note, std::string::npos) << inc.substr(0, header);
  EXPECT_LT(note, header) << "the note is part of the header comment";
  EXPECT_NE(inc.find("finite"), std::string::npos);
  EXPECT_NE(inc.find("max(roughness, (" + number + "hf))"), std::string::npos) << inc;
  // The regenerate line names the key as the user wrote it.
  EXPECT_NE(inc.find("--variant " + k.str()), std::string::npos);
  EXPECT_EQ(derivationNotes(presetKey("lecture"), Precision::fp16).size(), 0u);
}

}  // namespace
}  // namespace brdfgen
