#include "field/field_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

namespace sp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(FieldParams, defaultsAreTableII)
{
    const FieldParams p;
    EXPECT_DOUBLE_EQ(p.wf, 0.8);
    EXPECT_DOUBLE_EQ(p.wp, 2.797);
    EXPECT_DOUBLE_EQ(p.ww, 0.13);
    EXPECT_DOUBLE_EQ(p.wb, 5.0);
    EXPECT_DOUBLE_EQ(p.rm, 2.5);
    EXPECT_DOUBLE_EQ(p.rowSpacing(), 3.597);
    EXPECT_TRUE(validate(p).has_value());
}

TEST(VehicleFootprint, physicalMinRadiusIsHalfWheelbaseOverTanDelta)
{
    const VehicleFootprint v;
    EXPECT_TRUE(validate(v).has_value());
    // READING-NOTES §3: L / (2 tan 30 deg) = 1.386 m.
    EXPECT_NEAR(v.physicalMinRadius(), 1.6 / (2.0 * std::tan(30.0 * kDeg)), 1e-12);
    EXPECT_NEAR(v.physicalMinRadius(), 1.386, 5e-4);

    // The steering limit that would make r_m = 2.5 m physical is about 17.7 deg.
    VehicleFootprint tight = v;
    tight.steerLimitRad = std::atan(1.6 / (2.0 * 2.5));
    EXPECT_NEAR(tight.steerLimitRad / kDeg, 17.7, 0.05);
    EXPECT_NEAR(tight.physicalMinRadius(), 2.5, 1e-12);
}

struct FieldCase {
    const char* field;
    std::function<void(FieldParams&)> spoil;
};

TEST(FieldParams, invalidValueNamesTheParameter)
{
    const FieldCase cases[] = {
        {"w_f", [](FieldParams& p) { p.wf = 0.0; }},   {"w_f", [](FieldParams& p) { p.wf = kNaN; }},
        {"w_p", [](FieldParams& p) { p.wp = -1.0; }},  {"w_w", [](FieldParams& p) { p.ww = -0.01; }},
        {"w_w", [](FieldParams& p) { p.ww = kInf; }},  {"w_b", [](FieldParams& p) { p.wb = 0.0; }},
        {"r_m", [](FieldParams& p) { p.rm = -2.5; }},  {"r_m", [](FieldParams& p) { p.rm = kInf; }},
    };
    for (const auto& c : cases) {
        FieldParams p;
        c.spoil(p);
        const auto r = validate(p);
        ASSERT_FALSE(r.has_value()) << c.field;
        EXPECT_EQ(r.error().field, QString::fromLatin1(c.field));
        EXPECT_EQ(r.error().kind, Error::Kind::Invalid);
        EXPECT_TRUE(r.error().message.contains(QString::fromLatin1(c.field))) << r.error().message.toStdString();
    }
    // Zero wheel clearance is a legal (if unwise) design value.
    FieldParams zero;
    zero.ww = 0.0;
    EXPECT_TRUE(validate(zero).has_value());
}

struct VehicleCase {
    const char* field;
    std::function<void(VehicleFootprint&)> spoil;
};

TEST(VehicleFootprint, invalidValueNamesTheParameter)
{
    const VehicleCase cases[] = {
        {"track", [](VehicleFootprint& v) { v.track = 0.0; }},
        {"bodyLength", [](VehicleFootprint& v) { v.bodyLength = -2.4; }},
        {"wheelbase", [](VehicleFootprint& v) { v.wheelbase = kNaN; }},
        {"tyreWidth", [](VehicleFootprint& v) { v.tyreWidth = -0.1; }},
        {"tyreWidth", [](VehicleFootprint& v) { v.tyreWidth = v.track; }},
        {"steerLimit", [](VehicleFootprint& v) { v.steerLimitRad = 0.0; }},
        {"steerLimit", [](VehicleFootprint& v) { v.steerLimitRad = std::numbers::pi / 2.0; }},
        {"steerLimit", [](VehicleFootprint& v) { v.steerLimitRad = kNaN; }},
    };
    for (const auto& c : cases) {
        VehicleFootprint v;
        c.spoil(v);
        const auto r = validate(v);
        ASSERT_FALSE(r.has_value()) << c.field;
        EXPECT_EQ(r.error().field, QString::fromLatin1(c.field));
        EXPECT_FALSE(r.error().message.isEmpty());
    }
    VehicleFootprint tyres;
    tyres.tyreWidth = 0.2;
    EXPECT_TRUE(validate(tyres).has_value());
}

TEST(FieldParams, wheelClearanceFromTrackAndBedWidth)
{
    const FieldParams p;
    const VehicleFootprint v;
    EXPECT_NEAR(wheelClearance(p, v), 0.13, 1e-12);  // READING-NOTES §3
    EXPECT_FALSE(wheelClearanceWarning(p, v).has_value());

    FieldParams odd = p;
    odd.ww = 0.2;
    const auto w = wheelClearanceWarning(odd, v);
    ASSERT_TRUE(w.has_value());
    EXPECT_TRUE(w->contains(QStringLiteral("0.200"))) << w->toStdString();
    EXPECT_TRUE(w->contains(QStringLiteral("0.130"))) << w->toStdString();
    // Not an error: the parameters stay valid.
    EXPECT_TRUE(validate(odd).has_value());
}

}  // namespace
}  // namespace sp
