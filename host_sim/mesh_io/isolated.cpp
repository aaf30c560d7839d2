// host_sim/mesh_io/isolated.cpp - see isolated.hpp.
#include "mesh_io/isolated.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <vector>

namespace q3d::sim {

namespace {

// The wire format: the result flag, the message, then each vector as a count and its bytes.
template <class T>
void put_vector(std::string& s, const std::vector<T>& v) {
    const std::uint64_t n = v.size();
    s.append(reinterpret_cast<const char*>(&n), sizeof n);
    if (!v.empty()) s.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

template <class T>
bool get_vector(const std::string& s, std::size_t& at, std::vector<T>& v) {
    std::uint64_t n = 0;
    if (s.size() - at < sizeof n) return false;
    std::memcpy(&n, s.data() + at, sizeof n);
    at += sizeof n;
    if (n > (s.size() - at) / sizeof(T)) return false;
    v.resize(static_cast<std::size_t>(n));
    if (n > 0) std::memcpy(v.data(), s.data() + at, static_cast<std::size_t>(n) * sizeof(T));
    at += static_cast<std::size_t>(n) * sizeof(T);
    return true;
}

std::string encode(bool ok, const std::string& err, const raw_mesh& m) {
    std::string s(1, ok ? '\1' : '\0');
    put_vector(s, std::vector<char>(err.begin(), err.end()));
    put_vector(s, m.positions);
    put_vector(s, m.normals);
    put_vector(s, m.triangles);
    put_vector(s, m.corner_normals);
    put_vector(s, m.colors);
    return s;
}

bool decode(const std::string& s, bool& ok, std::string& err, raw_mesh& m) {
    if (s.empty()) return false;
    ok = s[0] == '\1';
    std::size_t at = 1;
    std::vector<char> text;
    if (!get_vector(s, at, text) || !get_vector(s, at, m.positions) || !get_vector(s, at, m.normals) ||
        !get_vector(s, at, m.triangles) || !get_vector(s, at, m.corner_normals) || !get_vector(s, at, m.colors))
        return false;
    err.assign(text.begin(), text.end());
    return at == s.size();
}

void write_all(int fd, const std::string& s) {
    std::size_t done = 0;
    while (done < s.size()) {
        const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;
        done += static_cast<std::size_t>(n);
    }
}

// Reads until end of file or the deadline; false at the deadline.
bool read_until(int fd, std::chrono::steady_clock::time_point deadline, std::string& s) {
    char buf[1 << 16];
    for (;;) {
        using std::chrono::milliseconds;
        const auto left = std::chrono::duration_cast<milliseconds>(deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) return false;
        pollfd p{fd, POLLIN, 0};
        const int r = ::poll(&p, 1, static_cast<int>(left.count() > 60000 ? 60000 : left.count()));
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) continue;
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return true;
        s.append(buf, static_cast<std::size_t>(n));
    }
}

std::string seconds_text(double s) {
    const long whole = static_cast<long>(s + 0.5);
    return std::to_string(whole) + " s";
}

} // namespace

double parse_time_limit(std::size_t bytes) { return 10.0 + double(bytes) / double(1 << 20); }

bool run_isolated(const std::function<bool(raw_mesh&, std::string&)>& work, const std::string& name, double seconds,
                  raw_mesh& out, std::string& err) {
    int fds[2];
    if (::pipe(fds) != 0) return work(out, err);
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        return work(out, err);
    }
    if (pid == 0) {  // the child: parse, send, leave without running the parent's exit handlers
        ::close(fds[0]);
        raw_mesh m;
        std::string e;
        const bool ok = work(m, e);
        write_all(fds[1], encode(ok, e, m));
        ::close(fds[1]);
        ::_exit(0);
    }
    ::close(fds[1]);
    std::string reply;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    const bool finished =
        read_until(fds[0], std::chrono::time_point_cast<std::chrono::steady_clock::duration>(deadline), reply);
    ::close(fds[0]);
    if (!finished) ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    bool ok = false;
    if (!finished) {
        err = located(name, 0,
                      "the parser did not finish within " + seconds_text(seconds) + " (a malformed file it loops on)");
    } else if (WIFSIGNALED(status)) {
        err = located(name, 0, "the parser crashed on it (signal " + std::to_string(WTERMSIG(status)) + ", " +
                                   ::strsignal(WTERMSIG(status)) + ")");
    } else if (!decode(reply, ok, err, out)) {
        // A sanitizer build's handler turns the signal into an exit status.
        err = located(name, 0, "the parser crashed on it (exit status " + std::to_string(WEXITSTATUS(status)) +
                                   " without a result)");
        ok = false;
    }
    return ok;
}

} // namespace q3d::sim
