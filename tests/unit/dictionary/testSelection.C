// Run-time selection by `type` with a `<type>Coeffs` sub-dictionary (OpenFOAM's New()):
// the right factory gets the right coefficients; an unknown type lists the valid ones.
#include "dictionary.H"
#include "testCase.H"

using namespace packFoam;
using packFoam::test::contains;

namespace
{
struct Shape
{
    virtual ~Shape() = default;
    virtual double size() const = 0;
};
struct Circle : Shape
{
    double r;
    explicit Circle(const Dictionary& c) : r(c.get<double>("radius")) {}
    double size() const override { return r; }
};
struct Square : Shape
{
    double s;
    Square(const Dictionary& c, double scale) : s(scale * c.get<double>("side")) {}
    double size() const override { return s; }
};
SelectionTable<Shape, double> table()
{
    SelectionTable<Shape, double> t("shape");
    t.add("circle", [](const Dictionary& c, double) { return std::make_unique<Circle>(c); });
    t.add("square", [](const Dictionary& c, double k) { return std::make_unique<Square>(c, k); });
    return t;
}
} // namespace

TEST(Selection, CoeffsSubDictionary)
{
    const Dictionary d = Dictionary::parse("type square; squareCoeffs { side 2; } circleCoeffs { radius 1; }");
    EXPECT_DOUBLE_EQ(table().select(d, 3.0)->size(), 6.0);
}

TEST(Selection, InlineCoefficientsWithoutCoeffsDict)
{
    const Dictionary d = Dictionary::parse("type circle; radius 5;");
    EXPECT_DOUBLE_EQ(table().select(d, 1.0)->size(), 5.0);
}

TEST(Selection, UnknownTypeListsValidTypes)
{
    const Dictionary d = Dictionary::parse("\n\ntype sqare;\n", "constant/shapeDict");
    const auto e = test::expectIOError([&] { table().select(d, 1.0); });
    EXPECT_EQ(e.line(), 3);
    EXPECT_TRUE(contains(e.what(), "circle square"));
    EXPECT_TRUE(contains(e.what(), "did you mean 'square'"));
    EXPECT_TRUE(contains(e.what(), "constant/shapeDict"));
}
