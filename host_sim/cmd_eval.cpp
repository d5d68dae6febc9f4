// imu-sim eval: BROAD inclination RMSE (and max, heading drift, convergence time) of estimates
// against the truth in sample CSVs. TRUTH is a sample file or a folder of them; the estimates come
// from ESTIMATE (a CSV, or for a folder: ESTDIR/<trial>.csv with <trial> the truth file name
// without .csv/.csv.gz) or are computed in-process with --filter NAME[,NAME...].
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "host_sim/lib/cli.hpp"
#include "host_sim/lib/command.hpp"
#include "host_sim/lib/eval.hpp"
#include "host_sim/lib/truth.hpp"

namespace {

namespace fs = std::filesystem;

std::string trial_stem(const fs::path& p) {
    std::string n = p.filename().string();
    for (const char* ext : {".csv.gz", ".csv"}) {
        const std::string e = ext;
        if (n.size() > e.size() && n.compare(n.size() - e.size(), e.size(), e) == 0) {
            return n.substr(0, n.size() - e.size());
        }
    }
    return n;
}

struct Cell {
    std::string trial, column;
    imu_sim::EvalResult r;
};

std::vector<std::string> split_names(const std::string& s) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= s.size()) {
        const std::size_t comma = s.find(',', start);
        out.push_back(
            s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) {
            break;
        }
        start = comma + 1;
    }
    return out;
}

void print_json(const std::vector<Cell>& cells, const std::vector<std::string>& columns,
                const std::map<std::string, double>& means) {
    std::printf("{\"trials\": [");
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const auto& c = cells[i];
        std::printf("%s\n  {\"trial\": \"%s\", \"estimate\": \"%s\", \"incl_rmse_deg\": %.6f, "
                    "\"incl_max_deg\": %.6f, \"incl_max_t_s\": %.6f, \"samples_used\": %zu, "
                    "\"heading_drift_deg\": %.6f, \"convergence_s\": %s}",
                    i != 0 ? "," : "", c.trial.c_str(), c.column.c_str(), c.r.incl_rmse_deg,
                    c.r.incl_max_deg, c.r.incl_max_t_s, c.r.samples_used, c.r.heading_drift_deg,
                    std::isnan(c.r.convergence_s) ? "null"
                                                  : std::to_string(c.r.convergence_s).c_str());
    }
    std::printf("],\n \"mean_incl_rmse_deg\": {");
    for (std::size_t i = 0; i < columns.size(); ++i) {
        std::printf("%s\"%s\": %.6f", i != 0 ? ", " : "", columns[i].c_str(), means.at(columns[i]));
    }
    std::printf("}}\n");
}

int run(const std::vector<std::string>& args) {
    imu_sim::cli::Parser parser(
        "imu-sim eval --truth TRUTH (ESTIMATE | --filter NAME[,NAME...]) [--json]",
        {{"truth", '\0', true, "PATH  sample CSV with truth, or a folder of them"},
         {"filter", '\0', true, "NAMES replay these variants in-process instead of ESTIMATE"},
         {"set", '\0', true, "K=V[,K=V] settings overrides for --filter (settings.hpp fields)"},
         {"json", '\0', false, "      machine-readable output"}});
    const auto parsed = parser.parse(args);
    if (!parsed) {
        std::fprintf(stderr, "imu-sim eval: %s\n%s", parser.error().c_str(),
                     parser.help_text().c_str());
        return 2;
    }
    if (parser.help_requested()) {
        std::printf("%s", parser.help_text().c_str());
        return 0;
    }
    const auto truth_arg = parsed->get("truth");
    const bool by_filter = parsed->has("filter");
    if (!truth_arg || parsed->positionals().size() != (by_filter ? 0u : 1u)) {
        std::fprintf(stderr,
                     "imu-sim eval: expected --truth TRUTH and either one ESTIMATE or "
                     "--filter\n%s",
                     parser.help_text().c_str());
        return 2;
    }
    std::vector<std::string> columns;
    if (by_filter) {
        for (const auto& n : split_names(*parsed->get("filter"))) {
            if (!imu_sim::filter_from_name(n)) {
                std::fprintf(stderr, "imu-sim eval: unknown filter '%s'\n", n.c_str());
                return 2;
            }
            columns.push_back(n);
        }
    } else {
        columns.push_back("estimate");
    }
    std::error_code ec;
    const fs::path truth_path = *truth_arg;
    const bool folder = fs::is_directory(truth_path, ec);
    std::vector<fs::path> truths;
    if (folder) {
        for (const auto& entry : fs::directory_iterator(truth_path, ec)) {
            const std::string n = entry.path().filename().string();
            if (entry.is_regular_file() && trial_stem(entry.path()) != n) {
                truths.push_back(entry.path());
            }
        }
        std::sort(truths.begin(), truths.end());
        if (truths.empty()) {
            std::fprintf(stderr, "imu-sim eval: %s: no .csv or .csv.gz files\n",
                         truth_arg->c_str());
            return 1;
        }
    } else {
        truths.push_back(truth_path);
    }

    std::vector<Cell> cells;
    for (const auto& t : truths) {
        // TRUTH: a sample CSV (scored rows: moving == 1) or an orientation CSV t_s,qw,qx,qy,qz
        // (every row scored), e.g. from `imu-sim gen --truth`.
        imu_sim::SampleFile truth;
        std::string load_error;
        if (!imu_sim::load_truth(t.string(), truth, load_error)) {
            std::fprintf(stderr, "imu-sim eval: %s\n", load_error.c_str());
            return 1;
        }
        if (by_filter && truth.gyro_fs_dps == 0) {
            std::fprintf(stderr,
                         "imu-sim eval: %s: --filter needs a sample CSV with sensor data, "
                         "not an orientation CSV\n",
                         t.string().c_str());
            return 2;
        }
        const auto* loaded_file = &truth;
        for (const auto& col : columns) {
            std::vector<imu_sim::EstimateRow> est;
            std::string error;
            if (by_filter) {
                imu_sim::FilterOptions o;
                o.kind = *imu_sim::filter_from_name(col);
                if (const auto set = parsed->get("set")) {
                    if (!imu_sim::parse_settings_overrides(*set, o, error)) {
                        std::fprintf(stderr, "imu-sim eval: %s\n", error.c_str());
                        return 2;
                    }
                }
                auto rep = imu_sim::replay_samples(*loaded_file, o);
                error = rep.error;
                est = std::move(rep.rows);
            } else {
                const fs::path e =
                    folder ? fs::path(parsed->positionals()[0]) / (trial_stem(t) + ".csv")
                           : fs::path(parsed->positionals()[0]);
                imu_sim::read_estimate_csv(e.string(), est, error);
            }
            imu_sim::EvalResult r;
            if (error.empty()) {
                r = imu_sim::evaluate(*loaded_file, est);
                error = r.error;
            }
            if (!error.empty()) {
                std::fprintf(stderr, "imu-sim eval: %s: %s\n", t.string().c_str(), error.c_str());
                return 1;
            }
            cells.push_back({trial_stem(t), col, r});
        }
    }
    std::map<std::string, double> means;
    for (const auto& col : columns) {
        double s = 0.0;
        int n = 0;
        for (const auto& c : cells) {
            if (c.column == col) {
                s += c.r.incl_rmse_deg;
                ++n;
            }
        }
        means[col] = s / n;
    }
    if (parsed->has("json")) {
        print_json(cells, columns, means);
        return 0;
    }
    if (cells.size() == 1) {
        const auto& r = cells[0].r;
        std::printf("incl_rmse_deg=%.4f\nincl_max_deg=%.4f (at t_s=%.6f)\nsamples_used=%zu\n"
                    "heading_drift_deg=%.3f\nconvergence_s=%.3f\n",
                    r.incl_rmse_deg, r.incl_max_deg, r.incl_max_t_s, r.samples_used,
                    r.heading_drift_deg, r.convergence_s);
        return 0;
    }
    std::printf("%-48s", "trial (inclination RMSE, deg)");
    for (const auto& col : columns) {
        std::printf(" %13s", col.c_str());
    }
    std::printf("\n");
    for (std::size_t i = 0; i < cells.size(); i += columns.size()) {
        std::printf("%-48s", cells[i].trial.c_str());
        for (std::size_t k = 0; k < columns.size(); ++k) {
            std::printf(" %13.4f", cells[i + k].r.incl_rmse_deg);
        }
        std::printf("\n");
    }
    std::printf("%-48s", "mean");
    for (const auto& col : columns) {
        std::printf(" %13.4f", means[col]);
    }
    std::printf("\n");
    return 0;
}

const bool registered =
    imu_sim::register_command({"eval", "inclination RMSE of estimates against BROAD truth", &run});

} // namespace
