#include <fmt/format.h>

#include <memory>

#include "commands.h"
#include "leo/core/output_folder.h"
#include "leo/core/error.h"
#include "leo/core/progress.h"
#include "leo/detect/ring_filter.h"
#include "leo/detect/training_set.h"

namespace leo::cli {

void addTrainCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("train", "Train the ring-filter CNN on a leosim dataset (BCE + Dice, Adam, 80/20 split by sequence)");
  struct Args {
    std::string dataset, out, checkpoints;
    detect::TrainingOptions training;
    int base_channels = 16;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--dataset", a->dataset, "Dataset folder (from leosim dataset)")->required();
  cmd->add_option("-o,--out", a->out, "Model file (.pt)")->required();
  cmd->add_option("--epochs", a->training.epochs, "Epochs (default 10)");
  cmd->add_option("--batch-size", a->training.batch_size, "Batch size (default 8)");
  cmd->add_option("--learning-rate", a->training.learning_rate, "Adam learning rate (default 1e-3)");
  cmd->add_option("--dice-weight", a->training.dice_weight, "Weight of the Dice term (default 0.5)");
  cmd->add_option("--seed", a->training.seed, "Seed (default 1)");
  cmd->add_option("--threads", a->training.threads, "Threads (default: all cores)");
  cmd->add_option("--base-channels", a->base_channels, "First encoder stage's channels (default 16)");
  cmd->add_option("--checkpoints", a->checkpoints, "Checkpoint folder (default: OUT.checkpoints); training resumes from it");
  cmd->callback([&action, a] {
    action = [a] {
      try {
        a->training.check();
      } catch (const OptionError& e) {
        throw InputError(flagForField(e.field()) + ": expected " + e.expected() + ", got " + e.got());
      }
      const auto samples = detect::readTrainingSet(a->dataset);
      prepareOutputFile(a->out);
      prepareOutputFolder(a->checkpoints.empty() ? a->out + ".checkpoints" : a->checkpoints, "--checkpoints");
      detect::RingFilter filter(detect::RingFilterOptions{a->base_channels, true, 1}, a->training.seed);
      fmt::print("ring filter: {} parameters; {} samples\n", filter.parameterCount(), samples.size());
      std::fflush(stdout);
      Progress progress("train", static_cast<std::uint64_t>(a->training.epochs), "epochs");
      const std::string ckpt = a->checkpoints.empty() ? a->out + ".checkpoints" : a->checkpoints;
      filter.train(samples, a->training, ckpt, [&](const detect::EpochReport& r) {
        fmt::print("epoch {:3d}: train loss {:.4f}, validation loss {:.4f}, validation IoU {:.3f}\n", r.epoch, r.train_loss, r.validation_loss,
                   r.validation_iou);
        std::fflush(stdout);  // one line per epoch in logs too
        progress.advance();
      });
      filter.save(a->out);
      fmt::print("wrote {}\n", a->out);
      return 0;
    };
  });
}

}  // namespace leo::cli
