#include "serve/file_server.h"

#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <netinet/in.h>
#include <poll.h>
#include <sstream>
#include <sys/socket.h>
#include <unistd.h>

#include "errors.h"

namespace oh {
namespace {

std::string contentType(const std::string& path)
{
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".html") return "text/html; charset=utf-8";
    if (ext == ".js") return "text/javascript; charset=utf-8";
    if (ext == ".json") return "application/json";
    if (ext == ".png") return "image/png";
    if (ext == ".svg") return "image/svg+xml";
    if (ext == ".csv" || ext == ".toml") return "text/plain; charset=utf-8";
    return "application/octet-stream";
}

std::string reply(const std::string& status, const std::string& type, const std::string& body, bool head)
{
    // no-store: the run rewrites frames/index.js and run.js; the page must see the new ones.
    return fmt::format("HTTP/1.0 {}\r\nContent-Type: {}\r\nContent-Length: {}\r\nCache-Control: no-store\r\n"
                       "Connection: close\r\n\r\n{}", status, type, body.size(), head ? "" : body);
}

} // namespace

FileServer::FileServer(std::string dir, int port) : dir_(std::move(dir))
{
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (listen_fd_ < 0) throw InputError(fmt::format("--serve {}: cannot open a socket ({})", port, std::strerror(errno)));
    const int yes = 1;
    ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(uint16_t(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK); // loopback only: nothing outside this machine sees it
    if (port < 0 || port > 65535 || ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
        ::listen(listen_fd_, 16) != 0) {
        const std::string why = port < 0 || port > 65535 ? "allowed: 0 to 65535" : std::strerror(errno);
        ::close(listen_fd_);
        throw InputError(fmt::format("--serve {}: cannot listen on 127.0.0.1:{} ({})", port, port, why));
    }
    socklen_t len = sizeof addr;
    ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
    port_ = ntohs(addr.sin_port);
    thread_ = std::thread([this] { serve(); });
}

FileServer::~FileServer()
{
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    ::close(listen_fd_);
}

std::string FileServer::respond(const std::string& request_line) const
{
    std::istringstream in(request_line);
    std::string method, target;
    in >> method >> target;
    const bool head = method == "HEAD";
    if (method != "GET" && !head) return reply("405 Method Not Allowed", "text/plain", "GET or HEAD only\n", head);
    std::string path = target.substr(0, target.find_first_of("?#"));
    if (path.empty() || path[0] != '/' || path.find("..") != std::string::npos || path.find('\\') != std::string::npos)
        return reply("400 Bad Request", "text/plain", "bad path\n", head);
    if (path.back() == '/') path += "index.html";
    const std::filesystem::path file = std::filesystem::path(dir_) / path.substr(1);
    std::ifstream f(file, std::ios::binary);
    if (!std::filesystem::is_regular_file(file) || !f) return reply("404 Not Found", "text/plain", "not found\n", head);
    std::ostringstream body;
    body << f.rdbuf();
    return reply("200 OK", contentType(file.string()), body.str(), head);
}

void FileServer::serve()
{
    while (!stop_) {
        pollfd p{listen_fd_, POLLIN, 0};
        if (::poll(&p, 1, 100) <= 0) continue; // wake every 0.1 s to see stop_
        const int fd = ::accept(listen_fd_, nullptr, nullptr);
        if (fd < 0) continue;
        // Read the request up to the end of its headers (closing with unread data would reset
        // the connection); only the request line is used. A client silent for 2 s is dropped.
        std::string request;
        char buf[2048];
        pollfd c{fd, POLLIN, 0};
        while (request.find("\r\n\r\n") == std::string::npos && request.find("\n\n") == std::string::npos &&
               request.size() < 65536 && ::poll(&c, 1, 2000) > 0) {
            const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
            if (n <= 0) break;
            request.append(buf, size_t(n));
        }
        const std::string out = respond(request.substr(0, request.find_first_of("\r\n")));
        for (size_t sent = 0; sent < out.size();) {
            const ssize_t n = ::send(fd, out.data() + sent, out.size() - sent, MSG_NOSIGNAL);
            if (n <= 0) break;
            sent += size_t(n);
        }
        ::close(fd);
    }
}

} // namespace oh
