// Friction and rolling against textbook mechanics:
//  - a sphere launched sliding (v0, no spin) on a floor reaches pure rolling at 5/7 v0 at
//    t = 2 v0 / (7 mu g);
//  - on an incline (gravity tilted by theta), with rolling blocked by a strong rolling
//    resistance, static friction holds below atan(mu) and the sphere slides above it with
//    acceleration g (sin theta - mu cos theta);
//  - a sphere rolling without slip under constant rolling torque muR R m g decelerates at
//    5/7 muR g;
//  - two touching spheres rotating rigidly feel no tangential force.
#include "scene.H"

using namespace packFoam;
using namespace packFoam::test;

namespace
{
const scalar g0 = 9.81;
const scalar R = 4e-6;

template<class Model>
struct Floor
{
    ParticleCloud cloud;
    std::unique_ptr<Stepper<Model>> stepper;
    scalar dt;

    Floor(const Model& model, const typename Model::Coefficients& c, const vector& gravity, const vector& U, const vector& omega)
    {
        const Box b = box(2e-3, true, 1e-4);
        // Start at the static overlap of the sphere's weight: m g = 2/3 E sqrt(R) d^(3/2).
        const scalar m = sphereMass(R);
        const scalar d = std::pow(1.5 * m * gravity.norm() / (c.normal.E * std::sqrt(R)), 2.0 / 3.0);
        addSphere(cloud, vector(1e-4, 1e-3, R - d), R, U, omega);
        setMass(cloud);
        dt = 1e-8;
        StepperSettings st;
        st.skin = 0.1 * R;
        stepper = std::make_unique<Stepper<Model>>(model, table<Model>(c), b, gravity, st, cloud);
        stepper->initialise(cloud, 0, dt, false);
    }
    void run(scalar time)
    {
        const long n = long(std::llround(time / dt));
        for (long k = 0; k < n; ++k) stepper->step(cloud, dt);
    }
};

// Damping to quench the bounce: e ~ 0.5 at 1 mm/s.
scalar dampedGammaN()
{
    return gammaNForRestitution(0.5, 1e-3, hertz(0).E, R, sphereMass(R));
}
} // namespace

TEST(Friction, SlidingToRollingAtFiveSevenths)
{
    using Model = ContactModel<HertzViscoelastic, MindlinDeresiewicz, NoRolling>;
    const scalar mu = 0.3, v0 = 2e-3;
    Floor<Model> f(Model(), {hertz(dampedGammaN()), mindlin(mu), {}}, vector(0, 0, -g0), vector(v0, 0, 0), vector::Zero());
    const scalar tRoll = 2 * v0 / (7 * mu * g0);
    // Find when the contact point stops slipping: v - omega_y R -> 0.
    scalar tStick = -1, t = 0;
    while (t < 1.5 * tRoll)
    {
        f.run(1e-6);
        t += 1e-6;
        const scalar slip = f.cloud.U()[0].x() - f.cloud.omega()[0].y() * R;
        if (tStick < 0 && slip < 1e-3 * v0) tStick = t;
    }
    EXPECT_NEAR(f.cloud.U()[0].x() / v0, 5.0 / 7.0, 5e-3);
    EXPECT_NEAR(tStick / tRoll, 1.0, 0.03);
    // Rolling: omega_y = +v/R for motion along +x on a floor below (n = +z).
    EXPECT_NEAR(f.cloud.omega()[0].y() * R / f.cloud.U()[0].x(), 1.0, 1e-2);
}

TEST(Friction, StaticFrictionOnInclineBelowAndAboveAtanMu)
{
    using Model = ContactModel<HertzViscoelastic, MindlinDeresiewicz, ConstantTorqueRolling>;
    const scalar mu = 0.3, muR = 1.0; // rolling blocked up to tan(theta) = 1
    for (const scalar dTheta : {-0.05, 0.05})
    {
        const scalar theta = std::atan(mu) + dTheta;
        const vector gravity(g0 * std::sin(theta), 0, -g0 * std::cos(theta));
        Floor<Model> f(Model(), {hertz(dampedGammaN()), mindlin(mu), {muR}}, gravity, vector::Zero(), vector::Zero());
        f.run(2e-4); // settle the start
        const scalar x0 = f.cloud.position()[0].x(), v0 = f.cloud.U()[0].x();
        const scalar T = 5e-4;
        f.run(T);
        const scalar dx = f.cloud.position()[0].x() - x0;
        if (dTheta < 0)
        {
            EXPECT_LT(std::abs(dx), 1e-3 * R) << "held below atan(mu)";
        }
        else
        {
            const scalar a = g0 * (std::sin(theta) - mu * std::cos(theta));
            const scalar expected = v0 * T + 0.5 * a * T * T;
            EXPECT_NEAR(dx / expected, 1.0, 0.02) << "slides above atan(mu)";
        }
    }
}

TEST(Friction, RollingResistanceDecelerationIsFiveSeventhsMuRG)
{
    using Model = ContactModel<HertzViscoelastic, MindlinDeresiewicz, ConstantTorqueRolling>;
    const scalar mu = 0.3, muR = 0.002, v0 = 1e-3;
    Floor<Model> f(Model(), {hertz(dampedGammaN()), mindlin(mu), {muR}}, vector(0, 0, -g0), vector(v0, 0, 0),
                   vector(0, v0 / R, 0));
    f.run(1e-4);
    const scalar t1 = 1e-4, v1 = f.cloud.U()[0].x();
    f.run(2e-3);
    const scalar t2 = t1 + 2e-3, v2 = f.cloud.U()[0].x();
    const scalar a = (v2 - v1) / (t2 - t1);
    EXPECT_NEAR(a / (-5.0 / 7.0 * muR * g0), 1.0, 0.03);
}

TEST(Friction, RigidlyRotatingPairHasNoSpuriousTangentialForce)
{
    using Model = ContactModel<HertzViscoelastic, MindlinDeresiewicz, NoRolling>;
    ParticleCloud cloud;
    const vector centre(5e-4, 5e-4, 5e-4);
    const vector W(0, 0, 50.0); // rad/s about z through the centre
    const scalar overlap = 1e-3 * R;
    const vector ri = centre + vector(R - overlap / 2, 0, 0), rj = centre - vector(R - overlap / 2, 0, 0);
    addSphere(cloud, ri, R, W.cross(ri - centre), W);
    addSphere(cloud, rj, R, W.cross(rj - centre), W);
    setMass(cloud);
    StepperSettings st;
    st.skin = 0.1 * R;
    Stepper<Model> s(Model(), table<Model>({hertz(0), mindlin(0.3), {}}), box(1e-3), vector::Zero(), st, cloud);
    const scalar dt = 1e-9;
    s.initialise(cloud, 0, dt, false);
    scalar maxRatio = 0;
    // While the overlap is still ~ its initial value (the pair separates within ~250
    // steps and the free flight is not a rigid rotation: its slip grows as t^3, while the
    // paper's lever arms Ri, Rj would slip at omega deltaN from the first step, giving a
    // ratio ~6e-6 here).
    for (int k = 0; k < 30; ++k)
    {
        s.step(cloud, dt);
        const vector F = cloud.force()[0];
        const vector n = (cloud.position()[0] - cloud.position()[1]).normalized();
        const vector Ft = F - F.dot(n) * n;
        if (F.norm() > 0) maxRatio = std::max(maxRatio, Ft.norm() / (0.3 * F.norm()));
    }
    EXPECT_LT(maxRatio, 1e-6);
}
