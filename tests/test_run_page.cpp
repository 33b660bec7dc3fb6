// The run page's data files: a frame read back as JSON holds the world's particles, polygons,
// walls and touching contacts; the page itself names the data files and the elements the
// browser test (tests/page_test.py) reads.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "output_scene.h"
#include "run_page.h"
#include "snapshot.h"

using namespace oh;

namespace {

/// The object passed in "OREHOLD.frame(k, {...});", and k.
std::pair<int, nlohmann::json> readFrame(const std::string& js)
{
    const std::string head = "OREHOLD.frame(";
    REQUIRE(js.rfind(head, 0) == 0);
    const size_t comma = js.find(',');
    const size_t end = js.rfind(");");
    REQUIRE(end != std::string::npos);
    return {std::stoi(js.substr(head.size(), comma - head.size())),
            nlohmann::json::parse(js.substr(comma + 1, end - comma - 1))};
}

template <class Record>
size_t touching(const std::vector<Record>& cs)
{
    size_t n = 0;
    for (const Contact& c : cs) n += c.touching;
    return n;
}

} // namespace

TEST_CASE("page frame: every particle, polygon, wall and touching contact, to 6 significant digits (relative 5e-6)")
{
    for (const World& w : {test::outputScene(), test::outputPolygonScene()}) {
        const auto [index, f] = readFrame(pageFrameJs(w, 7));
        CHECK(index == 7);
        const Particles& p = w.particles();
        CHECK(f["t"].get<double>() == doctest::Approx(w.time()).epsilon(1e-5));
        REQUIRE(f["x"].size() == p.size());
        const std::vector<double> load = contactLoad(w);
        for (size_t i = 0; i < p.size(); ++i) {
            CHECK(f["x"][i].get<double>() == doctest::Approx(p.pos[i].x()).epsilon(1e-5));
            CHECK(f["y"][i].get<double>() == doctest::Approx(p.pos[i].y()).epsilon(1e-5));
            CHECK(f["r"][i].get<double>() == doctest::Approx(p.radius[i]).epsilon(1e-5));
            CHECK(f["fields"]["speed"][i].get<double>() == doctest::Approx(p.vel[i].norm()).epsilon(1e-5));
            CHECK(f["fields"]["load"][i].get<double>() == doctest::Approx(load[i]).epsilon(1e-5));
            CHECK(f["fields"]["contacts"][i].get<int>() == p.contact_count[i]);
        }
        REQUIRE(f["poly"].size() == test::polygonCount(w));
        for (const auto& poly : f["poly"]) {
            const size_t i = poly[0].get<size_t>();
            REQUIRE_FALSE(p.isDisc(i));
            REQUIRE(poly.size() == 1 + 2 * size_t(p.shapes[p.shape[i]].count));
            CHECK(poly[1].get<double>() == doctest::Approx(p.vertex(i, 0).x()).epsilon(1e-5));
            CHECK(poly[2].get<double>() == doctest::Approx(p.vertex(i, 0).y()).epsilon(1e-5));
        }
        CHECK(f["walls"].size() == w.walls().size());
        CHECK(f["chains"].size() == 3 * touching(w.contacts().particle));
        CHECK(f["wallChains"].size() == 5 * touching(w.contacts().wall));
        for (size_t k = 0; k < w.walls().size(); ++k) {
            CHECK(f["walls"][k][0].get<double>() == doctest::Approx(w.wallStates()[k].a.x()).epsilon(1e-5));
            CHECK(f["walls"][k][3].get<double>() == doctest::Approx(w.wallStates()[k].b.y()).epsilon(1e-5));
            CHECK(f["walls"][k][4].get<int>() == int(w.wallStates()[k].active));
        }
        CHECK(touching(w.contacts().particle) > 0);
        // The normal force on each wall, summed from the file, is the contacts' sum.
        std::vector<double> fn_sum(w.walls().size(), 0.0), fn_json(w.walls().size(), 0.0);
        for (const Contact& c : w.contacts().wall) fn_sum[c.j] += c.touching ? c.f_n : 0;
        for (size_t k = 0; k < f["wallChains"].size(); k += 5)
            fn_json[f["wallChains"][k + 1].get<size_t>()] += f["wallChains"][k + 4].get<double>();
        for (size_t k = 0; k < w.walls().size(); ++k) CHECK(fn_json[k] == doctest::Approx(fn_sum[k]).epsilon(1e-5));
    }
}

TEST_CASE("page: the index names its data files and the elements the browser test reads")
{
    CHECK(pageFrameIndexJs(4) == "OREHOLD.frameIndex(4);\n");
    CHECK(pageFramePath(12) == "frames/frame_00012.js");
    const std::string& html = runPageHtml();
    for (const char* s : {"<script src=\"run.js\">", "<script src=\"frames/index.js\">", "id=\"frame-slider\"",
                          "id=\"frame-shown\"", "id=\"numbers\"", "id=\"scene\"", "frames/frame_"})
        CHECK_MESSAGE(html.find(s) != std::string::npos, s);
    CHECK(html.find("fetch(") == std::string::npos); // file:// pages cannot fetch
}
