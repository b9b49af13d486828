#include "upstream.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "common/strings.h"

namespace q3 {

int runUpstream(const std::string& stage, const std::vector<std::string>& args, Log& log) {
    const char* up = std::getenv("Q3MAP2_UPSTREAM");
    if (!up || !*up) {
        log.error(format("stage %s is not part of this q3map2, whose stages are -bsp, -light, -preview, -info, "
                         "-fixaas and -ssbump. Set Q3MAP2_UPSTREAM to the path of an upstream q3map2 binary "
                         "(for example export Q3MAP2_UPSTREAM=/opt/netradiant/q3map2) and this command "
                         "will run it with the same arguments.",
                         stage.c_str()));
        return 2;
    }
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(up));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::fflush(nullptr);
    pid_t pid = fork();
    if (pid < 0) {
        log.error(format("cannot start %s: %s", up, std::strerror(errno)));
        return 2;
    }
    if (pid == 0) {
        execv(up, argv.data());
        std::fprintf(stderr, "ERROR: cannot run Q3MAP2_UPSTREAM=%s: %s\n", up, std::strerror(errno));
        _exit(127);
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace q3
