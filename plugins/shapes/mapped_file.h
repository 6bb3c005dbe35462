// A mesh file's bytes mapped read-only into memory: the readers parse it in place, so a large
// binary mesh costs no copy and no fresh pages for its bytes.
#pragma once

#include "radiant/error.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace radiant {

class MappedFile {
public:
    /// Maps `path`; throws radiant::Error ("cannot open the file: ...") when it cannot.
    explicit MappedFile(const std::string &path) {
        int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0) throw Error(std::string("cannot open the file: ") + std::strerror(errno));
        struct stat st {};
        if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
            ::close(fd);
            throw Error("cannot open the file: not a regular file");
        }
        m_size = size_t(st.st_size);
        if (m_size > 0) {
            void *p = ::mmap(nullptr, m_size, PROT_READ, MAP_PRIVATE, fd, 0);
            if (p == MAP_FAILED) {
                ::close(fd);
                throw Error(std::string("cannot read the file: ") + std::strerror(errno));
            }
            ::madvise(p, m_size, MADV_SEQUENTIAL);
            m_data = static_cast<const unsigned char *>(p);
        }
        ::close(fd);
    }
    ~MappedFile() {
        if (m_data) ::munmap(const_cast<unsigned char *>(m_data), m_size);
    }
    MappedFile(const MappedFile &) = delete;
    MappedFile &operator=(const MappedFile &) = delete;

    const unsigned char *data() const { return m_data; }
    size_t size() const { return m_size; }

private:
    const unsigned char *m_data = nullptr;
    size_t m_size = 0;
};

} // namespace radiant
