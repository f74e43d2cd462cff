// The effects of transitions on the task's knowledge (TaskBelief), applied when they fire.

#include <functional>

#include "control/task/vocabulary.h"
#include "control/task/vocabulary/standard_vocabulary.h"
#include "control/task/vocabulary/vocabulary_support.h"

namespace kitchensim::control::vocabulary {
namespace {

struct Parameters {
  std::string text;
  bool value = true;
};

using Action = std::function<void(const Parameters&, TickContext&)>;

class Effect : public TaskEffect {
 public:
  Effect(Parameters p, Action action) : p_(std::move(p)), action_(std::move(action)) {}
  void Apply(TickContext& tick) const override { action_(p_, tick); }

 private:
  Parameters p_;
  Action action_;
};

void Add(Vocabulary& v, std::string name, std::string description, Schema<Parameters> schema,
         Action action) {
  VocabularyEntry<TaskEffect> entry{
      std::move(name), std::move(description), schema.specs(), "", {}};
  entry.build = [schema, action](const ParameterSource& source, const ParameterNames& names) {
    return std::unique_ptr<const TaskEffect>(
        std::make_unique<const Effect>(schema.Read(source, names), action));
  };
  v.Add(std::move(entry));
}

}  // namespace

void RegisterEffects(Vocabulary& v) {
  Schema<Parameters> note;
  note.Text("text", "", "the note", &Parameters::text).Required();
  Add(v, "note", "write a note to events.csv (category note)", note,
      [](const Parameters& p, TickContext& tick) { tick.belief.notes.push_back(p.text); });
  Schema<Parameters> carrying;
  carrying.Flag("value", "", "true: grasped; false: put down", &Parameters::value).Required();
  Add(v, "carrying", "the hand now carries the task's object, or no longer does", carrying,
      [](const Parameters& p, TickContext& tick) { tick.belief.carrying = p.value; });
  Add(v, "count_placed", "one more object of the task stands at its place", {},
      [](const Parameters&, TickContext& tick) { ++tick.belief.objects_placed; });
  Add(v, "reset_search", "a new sound: no search has been widened for it yet", {},
      [](const Parameters&, TickContext& tick) { tick.belief.widened_searches = 0; });
  Add(v, "count_widened_search",
      "count this as a widened search (T3): the next search accepts a wider angle and, finding "
      "nothing, gives up",
      {}, [](const Parameters&, TickContext& tick) { ++tick.belief.widened_searches; });
  Add(v, "target_fallen_object",
      "the fallen object the search found is now the target (T1: approach it where it lies)", {},
      [](const Parameters&, TickContext& tick) {
        tick.belief.target.Reset(tick.belief.p_W_fallen);
      });
  Add(v, "queue_fallen_object",
      "the fallen object the search found is picked after the current one (T2)", {},
      [](const Parameters&, TickContext& tick) {
        tick.belief.pending.push_back(tick.belief.p_W_fallen);
      });
  Add(v, "next_queued_object",
      "the primary task again, for the first queued object: it is now where the task's object "
      "is expected, and goes task.place_step beside the last place",
      {}, [](const Parameters&, TickContext& tick) {
        TaskBelief& b = tick.belief;
        if (b.pending.empty()) return;
        b.p_W_search = b.pending.front();
        b.pending.erase(b.pending.begin());
        b.p_W_place.head<2>() += tick.model.spec().place_step_W;
        b.places.push_back(b.p_W_place);
        b.target.Reset(Eigen::Vector3d::Constant(TaskBelief::kNaN));
        b.p_W_look = b.p_W_search;
      });
  Add(v, "give_up_queued_object",
      "the queued object being looked for is given up: its place is freed", {},
      [](const Parameters&, TickContext& tick) {
        TaskBelief& b = tick.belief;
        if (b.places.size() < 2) return;
        b.places.pop_back();
        b.p_W_place.head<2>() -= tick.model.spec().place_step_W;
      });
  Add(v, "target_dropped_object",
      "the object slipped out of the hand: it is expected below the tcp, standing on the "
      "support, and the target starts again from the next measurement",
      {}, [](const Parameters&, TickContext& tick) {
        TaskBelief& b = tick.belief;
        Eigen::Vector3d p_W = tick.p_WE();
        p_W.z() = tick.model.spec().surface_z_m + 0.5 * tick.model.spec().object_height_m;
        b.p_W_search = p_W;
        b.target.Reset(p_W);
      });
  Add(v, "target_touched_object",
      "the object a touch search found is the target: where the tcp closed on it, standing on "
      "the support",
      {}, [](const Parameters&, TickContext& tick) {
        TaskBelief& b = tick.belief;
        if (!b.p_W_touched) return;
        Eigen::Vector3d p_W = *b.p_W_touched;
        p_W.z() = tick.model.spec().surface_z_m + 0.5 * tick.model.spec().object_height_m;
        b.target.Reset(p_W);
      });
}

}  // namespace kitchensim::control::vocabulary
