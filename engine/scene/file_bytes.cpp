#include "file_bytes.h"

#include <zlib.h>

#include <cerrno>
#include <cctype>
#include <cstring>
#include <fstream>
#include <memory>

namespace tessera::scene::detail {

namespace {

std::string read_plain(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw MeshFileError("cannot open '" + path.string() + "': " + std::strerror(errno));
    std::string bytes;
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    if (size > 0) bytes.resize(static_cast<std::size_t>(size));
    if (size > 0 && !in.read(bytes.data(), size)) throw MeshFileError("'" + path.string() + "': read error");
    return bytes;
}

std::string read_gzip(const std::filesystem::path& path) {
    struct Closer {
        void operator()(gzFile_s* f) const { gzclose(f); }
    };
    std::unique_ptr<gzFile_s, Closer> file(gzopen(path.c_str(), "rb"));
    if (!file) throw MeshFileError("cannot open '" + path.string() + "': " + std::strerror(errno));
    gzbuffer(file.get(), 1 << 17);
    std::string bytes;
    constexpr unsigned kChunk = 1u << 20;
    for (;;) {
        const std::size_t old = bytes.size();
        bytes.resize(old + kChunk);
        const int n = gzread(file.get(), bytes.data() + old, kChunk);
        if (n < 0) {
            int code = 0;
            const char* message = gzerror(file.get(), &code);
            throw MeshFileError("'" + path.string() + "': corrupt gzip data (" + message + ")");
        }
        bytes.resize(old + static_cast<std::size_t>(n));
        if (n == 0) break;
    }
    // gzread returns what it could before a premature end: zlib reports the
    // truncation only through gzerror.
    int code = Z_OK;
    const char* message = gzerror(file.get(), &code);
    if (code != Z_OK && code != Z_STREAM_END)
        throw MeshFileError("'" + path.string() + "': corrupt gzip data (" + message + ")");
    return bytes;
}

bool has_gz_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".gz";
}

}  // namespace

std::string read_file_bytes(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw MeshFileError("cannot open '" + path.string() + "': " +
                            (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file"));
    return has_gz_extension(path) ? read_gzip(path) : read_plain(path);
}

}  // namespace tessera::scene::detail
