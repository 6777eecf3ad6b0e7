#include <fmt/format.h>

#include <memory>
#include <optional>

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
    std::vector<std::string> datasets;
    std::string out, checkpoints, init;
    detect::TrainingOptions training;
    detect::RingFilterOptions network;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--dataset", a->datasets, "Dataset folder (from leosim dataset); repeat it to train on several as one")->required();
  cmd->add_option("-o,--out", a->out, "Model file (.pt)")->required();
  cmd->add_option("--epochs", a->training.epochs, "Epochs");
  cmd->add_option("--batch-size", a->training.batch_size, "Batch size");
  cmd->add_option("--learning-rate", a->training.learning_rate, "Adam learning rate");
  cmd->add_option("--dice-weight", a->training.dice_weight, "Weight of the Dice term");
  cmd->add_option("--seed", a->training.seed, "Seed");
  cmd->add_option("--threads", a->training.threads, "Threads (0: all cores)");
  cmd->add_option("--base-channels", a->network.base_channels, "First encoder stage's channels");
  cmd->add_option("--levels", a->network.levels, "Pooling stages: the receptive field grows as 2^levels");
  cmd->add_option("--convs-per-level", a->network.convs_per_level, "3x3 convs at each encoder level below full resolution");
  cmd->add_option("--bottleneck-convs", a->network.bottleneck_convs, "3x3 convs at the coarsest resolution");
  cmd->add_option("--max-channels", a->network.max_channels, "Channels double down the encoder up to this");
  cmd->add_option("--crop-px", a->training.crop_px, "Train on square crops of this side, a multiple of 2^levels (0: whole windows)");
  cmd->add_option("--ring-crop-fraction", a->training.ring_crop_fraction, "Share of crops placed on the ring where there is one");
  cmd->add_flag("--flips", a->training.flips, "Mirror training crops at random, horizontally and vertically");
  cmd->add_option("--focal-gamma", a->training.focal_gamma, "Focal loss gamma; 0 is plain BCE");
  cmd->add_flag("--marker-head", a->network.marker_head, "A second output for the three markers, trained on the dataset's marker labels");
  cmd->add_option("--marker-weight", a->training.marker_weight, "The marker head's loss beside the ring's");
  cmd->add_option("--checkpoints", a->checkpoints, "Checkpoint folder (default: OUT.checkpoints); training resumes from it");
  cmd->add_option("--init", a->init,
                  "Start from this trained model (fine-tuning: its weights and architecture; the architecture flags are then left out)");
  cmd->callback([&action, a, cmd] {
    action = [a, cmd] {
      // Fine-tuning starts from a model's weights, so its architecture is the model's: a flag that
      // would change it is refused rather than silently ignored.
      std::optional<detect::RingFilter> init;
      if (!a->init.empty()) {
        for (const char* flag :
             {"--base-channels", "--levels", "--convs-per-level", "--bottleneck-convs", "--max-channels", "--marker-head"})
          if (cmd->count(flag) > 0)
            throw InputError(fmt::format("{}: the network is --init's ({}); leave the architecture flags out", flag, a->init));
        init = detect::RingFilter::load(a->init);
        a->network = init->options();
      }
      try {
        a->training.check();
        a->network.check();
        detect::checkTrainingCrop(a->training, a->network);
      } catch (const OptionError& e) {
        throw flagError(e);
      }
      const auto samples = detect::readTrainingSets({a->datasets.begin(), a->datasets.end()});
      prepareOutputFile(a->out);
      prepareOutputFolder(a->checkpoints.empty() ? a->out + ".checkpoints" : a->checkpoints, "--checkpoints");
      detect::RingFilter filter = init ? std::move(*init) : detect::RingFilter(a->network, a->training.seed);
      fmt::print("ring filter: {} parameters{}; {} samples\n", filter.parameterCount(),
                 a->init.empty() ? "" : fmt::format(" from {}", a->init), samples.size());
      std::fflush(stdout);
      Progress progress("train", static_cast<std::uint64_t>(a->training.epochs), "epochs");
      const std::string ckpt = a->checkpoints.empty() ? a->out + ".checkpoints" : a->checkpoints;
      try {
        filter.train(samples, a->training, ckpt, [&](const detect::EpochReport& r) {
          fmt::print("epoch {:3d}: train loss {:.4f}, validation loss {:.4f}, validation IoU {:.3f}\n", r.epoch, r.train_loss,
                     r.validation_loss, r.validation_iou);
          std::fflush(stdout);  // one line per epoch in logs too
          progress.advance();
        });
      } catch (const OptionError& e) {  // a crop larger than the dataset's windows
        throw flagError(e);
      }
      filter.save(a->out);
      fmt::print("wrote {}\n", a->out);
      return 0;
    };
  });
}

}  // namespace leo::cli
