// Loads fine, then makes an invalid memory access (SIGSEGV) inside limit(). A write into a
// PROT_NONE page: a real fault, which no sanitizer check intercepts before it happens.
#include <sys/mman.h>
#include <unistd.h>

#include "broken_common.hpp"

namespace {
class CrashInLimit final : public broken::Fine {
 public:
  runsafe::LimitEvaluation limit(double) const override {
    void* page = ::mmap(nullptr, static_cast<std::size_t>(::sysconf(_SC_PAGESIZE)), PROT_NONE,
                        MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (page == MAP_FAILED) throw std::runtime_error("test-crash-in-limit: mmap failed");
    *static_cast<volatile int*>(page) = 1;  // SIGSEGV
    throw std::runtime_error("test-crash-in-limit: the write did not fault");
  }
};
std::unique_ptr<runsafe::Provision> create() { return std::make_unique<CrashInLimit>(); }
}  // namespace

RUNSAFE_PROVISION_PLUGIN("test-crash-in-limit", "0.0.1", "segfaults in limit", "SI", create)
