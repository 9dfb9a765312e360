#pragma once
// One guard for every transactional store (the bundle store, the report log):
// the changes made while a StoreBatch is open become durable together at
// commit(), and are all undone if it is destroyed first, exactly as if the
// process had been killed before commit(). One batch at a time per store; a
// batch must not outlive its store.

namespace covernet::core {

class StoreBatch;

// What a StoreBatch needs of a store: one transaction to begin, commit or roll back.
class Batchable {
 public:
  bool in_batch() const { return batch_open_; }

  // While commits are held, a batch's commit() leaves its transaction open
  // (durable only at release_held()), so that whoever hosts the store's
  // owner can make something else durable first: the lockstep host logs a
  // step's envelopes before the step's store writes count as done. A held
  // batch still counts as open: the next StoreBatch throws until released.
  void hold_commits() { hold_ = true; }
  bool holding() const { return held_; }
  // Commits the held batch, if there is one. If the commit throws, the
  // batch is rolled back (as if killed before it) and the error rethrown.
  void release_held();

 protected:
  // `what` names the store in errors ("bundle store").
  explicit Batchable(const char* what) : what_(what) {}
  ~Batchable() = default;

 private:
  friend class StoreBatch;
  // Called by StoreBatch only, never nested. If commit_batch() throws, the
  // batch stays open and is rolled back when the StoreBatch is destroyed.
  virtual void begin_batch() = 0;
  virtual void commit_batch() = 0;
  virtual void rollback_batch() noexcept = 0;

  const char* what_;
  bool batch_open_ = false;
  bool hold_ = false;  // commits are held
  bool held_ = false;  // a committed batch waits for release_held()
};

class StoreBatch {
 public:
  // Throws std::logic_error if `store` already has an open batch.
  explicit StoreBatch(Batchable& store);
  ~StoreBatch();
  StoreBatch(const StoreBatch&) = delete;
  StoreBatch& operator=(const StoreBatch&) = delete;

  // Throws std::logic_error if already committed. If the store cannot commit
  // it throws that error and the batch stays open (to be rolled back).
  void commit();
  bool committed() const { return !open_; }

 private:
  Batchable& store_;
  bool open_ = true;
};

}  // namespace covernet::core
