#include <bimesh/core/Error.h>
#include <bimesh/stage/Param.h>

#include <gtest/gtest.h>

using namespace bimesh;

namespace {
std::vector<ParamSpec> specs() {
  return {ParamSpec::integer("resolution", "Resolution", 128, 8, 2048).withUnit("cells"),
          ParamSpec::real("delta", "Snap distance", 0.2, 0.0, 0.5),
          ParamSpec::boolean("smooth", "Smooth", true),
          ParamSpec::length("edge", "Edge length", Length{0.01, true}, 0.0),
          ParamSpec::choice("domain", "Domain", "inside", {{"inside", "Inside", ""}, {"outside", "Outside", ""}})};
}
}  // namespace

TEST(Params, DefaultsAreFilledInAndLengthsResolvedAgainstTheDiagonal) {
  const ParamSet p = resolveParams(specs(), {}, 200.0, "test.stage");
  EXPECT_EQ(p.getInt("resolution"), 128);
  EXPECT_DOUBLE_EQ(p.getReal("delta"), 0.2);
  EXPECT_TRUE(p.getBool("smooth"));
  EXPECT_DOUBLE_EQ(p.getLength("edge"), 2.0);
  EXPECT_EQ(p.getString("domain"), "inside");
}

TEST(Params, TextValuesAreParsedByType) {
  ParamInput given;
  given["resolution"] = std::string("256");
  given["delta"] = std::string("0.25");
  given["smooth"] = std::string("off");
  given["edge"] = std::string("1.5%");
  given["domain"] = std::string("outside");
  const ParamSet p = resolveParams(specs(), given, 10.0, "test.stage");
  EXPECT_EQ(p.getInt("resolution"), 256);
  EXPECT_DOUBLE_EQ(p.getReal("delta"), 0.25);
  EXPECT_FALSE(p.getBool("smooth"));
  EXPECT_DOUBLE_EQ(p.getLength("edge"), 0.15);
  EXPECT_EQ(p.getString("domain"), "outside");
}

TEST(Params, AbsoluteLengthsStayAbsolute) {
  ParamInput given;
  given["edge"] = std::string("0.7");
  EXPECT_DOUBLE_EQ(resolveParams(specs(), given, 1000.0, "s").getLength("edge"), 0.7);
}

TEST(Params, TypedValuesAreCoerced) {
  ParamInput given;
  given["delta"] = ParamValue(std::int64_t(0));
  given["resolution"] = ParamValue(64.0);
  const ParamSet p = resolveParams(specs(), given, 1.0, "s");
  EXPECT_DOUBLE_EQ(p.getReal("delta"), 0.0);
  EXPECT_EQ(p.getInt("resolution"), 64);
}

static std::string errorOf(const ParamInput& given) {
  try {
    resolveParams(specs(), given, 1.0, "surface.remesh");
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(Params, ErrorsNameTheParameterAndWhatIsAllowed) {
  ParamInput a;
  a["resolution"] = std::string("4");
  EXPECT_NE(errorOf(a).find("'resolution'"), std::string::npos);
  EXPECT_NE(errorOf(a).find("between 8 and 2048"), std::string::npos);

  ParamInput b;
  b["resolutin"] = std::string("64");
  EXPECT_NE(errorOf(b).find("did you mean 'resolution'"), std::string::npos);
  EXPECT_NE(errorOf(b).find("surface.remesh"), std::string::npos);

  ParamInput c;
  c["domain"] = std::string("both");
  EXPECT_NE(errorOf(c).find("inside, outside"), std::string::npos);

  ParamInput d;
  d["smooth"] = std::string("maybe");
  EXPECT_NE(errorOf(d).find("true or false"), std::string::npos);

  ParamInput e;
  e["resolution"] = std::string("12abc");
  EXPECT_NE(errorOf(e).find("integer"), std::string::npos);

  ParamInput f;
  f["delta"] = std::string("nan");
  EXPECT_NE(errorOf(f).find("'delta'"), std::string::npos);

  ParamInput g;
  g["resolution"] = ParamValue(64.5);
  EXPECT_NE(errorOf(g).find("int"), std::string::npos);
}

TEST(Params, TextFormReadsBackToTheSameValue) {
  for (const ParamSpec& s : specs()) {
    const std::string text = formatParamValue(s.defaultValue);
    EXPECT_EQ(parseParamValue(s, text), s.defaultValue) << s.key << " " << text;
  }
  ParamSpec real = ParamSpec::real("x", "x", 0.1 + 0.2, -1, 1);
  EXPECT_EQ(parseParamValue(real, formatParamValue(real.defaultValue)), real.defaultValue);
}
