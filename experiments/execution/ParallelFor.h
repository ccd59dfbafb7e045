#pragma once
#include <algorithm>
#include <atomic>
#include <system_error>
#include <thread>
#include <vector>

namespace hopperlab {

// Calls task(k) for k = 0 .. count-1 on up to `jobs` threads (the caller's
// among them), each thread taking the next undone k: samples of unequal
// cost balance themselves. The tasks must not throw.
template <class Task>
void parallelFor(int count, int jobs, Task task) {
    std::atomic<int> next{0};
    auto worker = [&] {
        for (int k; (k = next.fetch_add(1)) < count;) task(k);
    };
    std::vector<std::thread> threads;
    const int n = std::max(1, std::min(jobs, count));
    // A thread the system will not start leaves its share to the others.
    for (int t = 1; t < n; ++t) {
        try {
            threads.emplace_back(worker);
        } catch (const std::system_error&) {
            break;
        }
    }
    worker();
    for (std::thread& t : threads) t.join();
}

}  // namespace hopperlab
