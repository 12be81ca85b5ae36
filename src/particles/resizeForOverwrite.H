#pragma once
// Resize a vector whose old contents are about to be overwritten: when it must grow, the old
// block is freed before the new one is taken (std::vector::resize would hold both while it
// copies values nobody reads), and the new block gets some headroom so that the small
// growths of a neighbour list between rebuilds do not reallocate every time.

#include <cstddef>
#include <vector>

namespace swf {

template<class T>
void resizeForOverwrite(std::vector<T>& v, std::size_t n, double headroom = 0.05)
{
    if (n > v.capacity())
    {
        std::vector<T>().swap(v);
        v.reserve(n + std::size_t(headroom * double(n)));
    }
    v.resize(n);
}

} // namespace swf
