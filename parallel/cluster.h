// The MPI ranks of a run started by `mpirun -n N secular ...`, as one object that main() owns.
//
// Every rank runs the same command on the same inputs (SPMD): it reads the spec, derives, and
// reaches the same grid; run_grid (parallel/grid.h) then spreads the grid's points over the
// ranks and gathers the results on rank 0, which alone goes on to write the outputs. The other
// ranks leave the command there (FollowRoot) and exit with rank 0's status (finish()).
//
// Only the thread that made the Cluster talks to MPI (MPI_THREAD_SERIALIZED is asked for: the
// worker threads of a rank never call it). Every wait polls with short sleeps instead of
// OpenMPI's busy-waiting blocking calls, which would take a core from the rank's own workers,
// and every wait of a rank other than 0 also watches for rank 0's last word (finish()), so that
// a rank 0 that stopped early (a bad spec, Ctrl-C) never leaves the others waiting.
//
// Built without MPI (libopenmpi-dev missing at configure time), join() returns nothing for a
// process that mpirun did not start, and refuses one that it did.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace secular::parallel {

// Thrown on a rank other than 0 when its part of a grid is done, or when rank 0 stopped: the
// command stops there (rank 0 writes the outputs). Not a std::exception, so that the catch
// clauses that turn failures into messages let it through; main() then exits with rank 0's
// status (Cluster::finish).
struct FollowRoot {};

// One message between ranks: its sender, its kind (tag) and its bytes.
struct Message {
    int source = 0;
    int tag = 0;
    std::vector<char> bytes;
};

class Cluster {
public:
    // The tags of the messages between ranks (one communicator of their own, duplicated from
    // MPI_COMM_WORLD: nothing else in the process can take them).
    enum Tag : int { request = 1, result, failed, assign, done, final_word, abort_run, go };

    // The ranks of this process when mpirun (OpenMPI, or another that sets PMI_SIZE) started
    // it with more than one rank; nothing otherwise. Throws std::runtime_error when it was
    // started so but MPI is not built in, or MPI_Init_thread fails.
    static std::unique_ptr<Cluster> join(int& argc, char**& argv);
    // Whether this build has MPI.
    static bool built_with_mpi();

    Cluster(const Cluster&) = delete;
    Cluster& operator=(const Cluster&) = delete;
    ~Cluster();  // MPI_Finalize

    [[nodiscard]] int rank() const { return rank_; }
    [[nodiscard]] int size() const { return size_; }
    [[nodiscard]] bool root() const { return rank_ == 0; }
    // Ranks on this machine: the default threads per rank share its cores.
    [[nodiscard]] int local_size() const { return local_size_; }

    // Rank 0 does `step` first (compiles the generated code into the cache), then tells the
    // others, which do it after (load it from the cache). `check` (the spec's hash) must be
    // the same on every rank: a rank that read another spec text stops with a message. A
    // failure of rank 0's step is thrown on every rank (as std::runtime_error elsewhere).
    void root_first(const std::function<void()>& step, const std::string& check) const;

    // The end of the run: rank 0 tells every rank its exit status and returns it; another rank
    // that stopped on its own (status != 0 before rank 0 told it anything) first says so to rank
    // 0 (its message, for rank 0's report), then waits for rank 0's status and returns it.
    int finish(int status, const std::string& message);

    // Whether rank 0 has told this rank how the run ends (a grid's end, or finish()).
    [[nodiscard]] bool told_by_root() const { return told_; }
    void set_told_by_root() const { told_ = true; }
    // Rank 0's exit status when it came with a message already (final_word).
    void set_final_status(int status) const { final_status_ = status; }
    // A new grid's number: its messages carry it, so that one left over from an earlier grid
    // (a request rank 0 had no more points for) is passed over.
    [[nodiscard]] std::uint64_t next_grid() const { return ++grids_; }

    // Point to point, in bytes (the ranks run one build on one kind of machine: doubles are sent
    // as they are in memory). Sends do not wait: a blocking MPI_Send of a message past the
    // eager limit spins in OpenMPI until the other rank takes it, on the core the rank's own
    // workers need (it took half the time of a rank's worker); the bytes are kept until MPI is
    // done with them (poll() and flush() look).
    void send(int destination, Tag tag, std::vector<char> bytes) const;
    // Waits (polling) until every send is complete.
    void flush() const;
    // The next message from `source` (or any rank: -1), of any tag, if one is there.
    [[nodiscard]] std::optional<Message> poll(int source) const;
    // Waits (polling) for the next message from rank 0; a final_word is taken in (its status
    // kept for finish()) and thrown as FollowRoot.
    [[nodiscard]] Message wait_for_root() const;

private:
    Cluster(int rank, int size, int local_size, void* communicator);
    int rank_ = 0;
    int size_ = 1;
    int local_size_ = 1;
    void* communicator_ = nullptr;  // the MPI_Comm (kept opaque: MPI's header stays in cluster.cpp)
    mutable bool told_ = false;
    mutable std::optional<int> final_status_;
    mutable std::uint64_t grids_ = 0;
    struct Pending;  // a send under way: its MPI_Request and bytes
    mutable std::vector<std::unique_ptr<Pending>> pending_;
    void progress_sends() const;
};

// Bytes of a message: fixed-size values and strings appended, read back in the same order.
class Packer {
public:
    template <typename T>
    Packer& put(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>, "only plain values travel as bytes");
        // resize and memcpy, not insert of a pointer range: GCC 12 warns (falsely) of a
        // memmove into an empty vector on the inlined insert.
        const std::size_t at = bytes_.size();
        bytes_.resize(at + sizeof(T));
        std::memcpy(bytes_.data() + at, &value, sizeof(T));
        return *this;
    }
    Packer& put_string(const std::string& s);
    Packer& put_doubles(const std::vector<double>& v);
    [[nodiscard]] const std::vector<char>& bytes() const { return bytes_; }

private:
    std::vector<char> bytes_;
};

class Unpacker {
public:
    explicit Unpacker(const std::vector<char>& bytes) : bytes_(bytes) {}
    template <typename T>
    T get() {
        T value{};
        take(&value, sizeof(T));
        return value;
    }
    std::string get_string();
    std::vector<double> get_doubles();
    [[nodiscard]] bool empty() const { return at_ == bytes_.size(); }

private:
    void take(void* out, std::size_t n);
    const std::vector<char>& bytes_;
    std::size_t at_ = 0;
};

}  // namespace secular::parallel
