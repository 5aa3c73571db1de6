#include "figures.h"

#include <algorithm>

std::optional<double> ratio(double ours, double reference) {
    if (!(reference > 0.0)) return std::nullopt;
    return ours / reference;
}

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}
