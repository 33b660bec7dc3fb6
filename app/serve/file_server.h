#pragma once
// `orehold run --serve PORT`: a small HTTP/1.0 server on 127.0.0.1 (loopback only) that serves the
// files of one run folder, so that its index.html can be watched while the run goes on. GET and
// HEAD only, no directory listings, no path outside the folder. It runs in its own thread and
// only reads files the run writes atomically, so the run never waits for it.
#include <atomic>
#include <string>
#include <thread>

namespace oh {

class FileServer {
public:
    /// Listens on 127.0.0.1:port (0: a free port). Throws InputError naming the port when it
    /// cannot listen (in use, not allowed).
    FileServer(std::string dir, int port);
    ~FileServer(); ///< stops and joins the thread
    FileServer(const FileServer&) = delete;
    FileServer& operator=(const FileServer&) = delete;

    int port() const { return port_; }

    /// The response to one request line ("GET /frames/index.js?r=3 HTTP/1.1"): status line,
    /// headers and body. Public for the tests.
    std::string respond(const std::string& request_line) const;

private:
    void serve();

    std::string dir_;
    int port_ = 0;
    int listen_fd_ = -1;
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

} // namespace oh
