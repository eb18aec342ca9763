#include "common/dds/domain_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace terrlab::dds {

namespace {
const char* kDir = "/tmp/terrlab-domains";

int open_lock(int id) {
  ::mkdir(kDir, 01777);
  const std::string path = std::string(kDir) + "/" + std::to_string(id) + ".lock";
  // Not O_CLOEXEC on purpose: the participants the run starts inherit the descriptor, so the domain stays
  // claimed until the last of them has exited -- a run started right after a killed coordinator would
  // otherwise share the domain with its dying participants.
  return ::open(path.c_str(), O_RDWR | O_CREAT, 0666);
}
}  // namespace

DomainLock DomainLock::claim(int first, int last) {
  const int span = last - first + 1;
  const int start = static_cast<int>(getpid() % span);
  for (int i = 0; i < span; ++i) {
    const int id = first + (start + i) % span;
    const int fd = open_lock(id);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return DomainLock(id, fd);
    ::close(fd);
  }
  throw std::runtime_error("no free DDS domain in " + std::to_string(first) + ".." + std::to_string(last) +
                           " (all held by other runs); pass --domain");
}

DomainLock DomainLock::fixed(int id) {
  const int fd = open_lock(id);
  if (fd >= 0) (void)::flock(fd, LOCK_SH | LOCK_NB);
  return DomainLock(id, fd);
}

DomainLock::DomainLock(DomainLock&& other) noexcept : id_(other.id_), fd_(other.fd_) { other.fd_ = -1; }

DomainLock::~DomainLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace terrlab::dds
