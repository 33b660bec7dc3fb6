// `orehold run --serve`: the answers of the loopback file server, without a network (respond()),
// and one real request over 127.0.0.1.
#include <doctest/doctest.h>

#include <arpa/inet.h>
#include <filesystem>
#include <fstream>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "errors.h"
#include "serve/file_server.h"

using namespace oh;
namespace fs = std::filesystem;

namespace {

fs::path servedDir()
{
    const fs::path d = fs::temp_directory_path() / ("orehold_serve_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d / "frames");
    std::ofstream(d / "index.html") << "<html>page</html>";
    std::ofstream(d / "frames/index.js") << "OREHOLD.frameIndex(2);\n";
    return d;
}

std::string body(const std::string& response) { return response.substr(response.find("\r\n\r\n") + 4); }

} // namespace

TEST_CASE("file server: files of the run folder, nothing outside it, GET and HEAD only")
{
    const fs::path d = servedDir();
    FileServer s(d.string(), 0);
    CHECK(s.port() > 0);
    const std::string page = s.respond("GET / HTTP/1.1");
    CHECK(page.rfind("HTTP/1.0 200 OK\r\n", 0) == 0);
    CHECK(page.find("Content-Type: text/html") != std::string::npos);
    CHECK(page.find("Content-Length: 17\r\n") != std::string::npos);
    CHECK(page.find("Cache-Control: no-store") != std::string::npos);
    CHECK(body(page) == "<html>page</html>");
    const std::string js = s.respond("GET /frames/index.js?r=123 HTTP/1.1"); // the page's cache-buster
    CHECK(js.find("text/javascript") != std::string::npos);
    CHECK(body(js) == "OREHOLD.frameIndex(2);\n");
    CHECK(body(s.respond("HEAD /index.html HTTP/1.1")).empty());
    CHECK(s.respond("GET /missing.js HTTP/1.1").rfind("HTTP/1.0 404", 0) == 0);
    CHECK(s.respond("GET /frames HTTP/1.1").rfind("HTTP/1.0 404", 0) == 0); // no listings
    CHECK(s.respond("GET /../etc/passwd HTTP/1.1").rfind("HTTP/1.0 400", 0) == 0);
    CHECK(s.respond("GET /frames/..%2f..%2fetc HTTP/1.1").rfind("HTTP/1.0 400", 0) == 0); // any ".." at all
    CHECK(s.respond("POST /index.html HTTP/1.1").rfind("HTTP/1.0 405", 0) == 0);

    // Over the loopback interface.
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(uint16_t(s.port()));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    REQUIRE(::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0);
    const std::string req = "GET /index.html HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
    REQUIRE(::send(fd, req.data(), req.size(), 0) == ssize_t(req.size()));
    std::string got;
    char buf[4096];
    for (ssize_t n; (n = ::recv(fd, buf, sizeof buf, 0)) > 0;) got.append(buf, size_t(n));
    ::close(fd);
    CHECK(got == page);

    CHECK_THROWS_AS(FileServer(d.string(), s.port()), InputError); // the port is taken
    CHECK_THROWS_WITH_AS(FileServer(d.string(), 70000), "--serve 70000: cannot listen on 127.0.0.1:70000 (allowed: 0 to 65535)",
                         InputError);
    fs::remove_all(d);
}
